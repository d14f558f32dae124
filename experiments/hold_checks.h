#pragma once
// The static-hold checks of an articulated-hand trial, its measures (TrialMetrics::measures,
// in the order of kHoldCheckKeys), taken at every step of the last kHoldCheckWindow_s of the
// hold (the whole hold if it is shorter), from the ideal fingertip contacts:
//
//   hold_force_balance  the largest |sum_tips f_on_object + m g| / (m g): a held, still object
//                       is carried by its fingertips alone, so their forces sum to its weight
//                       (1 when nothing holds it);
//   hold_cone_ratio     the largest |f_t| / (mu N) over the fingertip contact points: at most 1
//                       under Coulomb friction, 1 while a contact slides.
//
// NaN when the trial never reached that part of the hold.

#include "engine/hand_scene.h"

#include <string>
#include <vector>

namespace griplab::experiments {

inline const std::vector<std::string> kHoldCheckKeys = {"hold_force_balance", "hold_cone_ratio"};
inline constexpr double kHoldCheckWindow_s = 0.5;
/// The measure after the hold checks: the object's largest rotation in the palm frame since the
/// lift started [deg] (slip_tracker.h).
inline constexpr const char* kGraspRotationKey = "grasp_rotation_deg";
/// With other objects on the table: the largest displacement of any of them between the end
/// of the settle and the end of the trial [mm] (the measure after the hold checks).
inline constexpr const char* kOthersMovedKey = "others_moved_mm";

class HoldChecks {
 public:
  /// Adds the state after the last step of `scene` to the checks.
  void add(const engine::HandScene& scene, double object_mass_kg, double mu, double gravity_z_m_s2);
  /// The measures, in kHoldCheckKeys order.
  [[nodiscard]] std::vector<double> measures() const;

 private:
  bool measured_ = false;
  double worst_balance_ = 0.0;
  double worst_cone_ = 0.0;
  std::vector<engine::BodyContact> contacts_;
};

}  // namespace griplab::experiments
