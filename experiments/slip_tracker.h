#pragma once
// Slip of the object in the hand: its largest displacement in the hand frame H since the lift
// started and since the hold started [m], from the object's position in H after every step;
// and, where the orientation is given, its largest rotation in H since the lift started [rad]
// (the rotational slip of TacDexGrasp's insight (1)).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <optional>

namespace griplab::experiments {

class SlipTracker final {
 public:
  /// `p_H`: the object's centre of mass in the hand frame after this step; `lifted`: the lift
  /// or the hold is under way; `holding`: the hold is.
  void update(bool lifted, bool holding, const Eigen::Vector3d& p_H) {
    if (lifted) {
      if (!p_lift_H_) p_lift_H_ = p_H;
      since_lift_m_ = std::max(since_lift_m_, (p_H - *p_lift_H_).norm());
    }
    if (holding) {
      if (!p_hold_H_) p_hold_H_ = p_H;
      since_hold_m_ = std::max(since_hold_m_, (p_H - *p_hold_H_).norm());
    }
  }
  /// As above, with the object's orientation in H, R_HO.
  void update(bool lifted, bool holding, const Eigen::Vector3d& p_H, const Eigen::Quaterniond& q_HO) {
    update(lifted, holding, p_H);
    if (!lifted) return;
    if (!q_lift_HO_) q_lift_HO_ = q_HO;
    rotation_since_lift_rad_ = std::max(rotation_since_lift_rad_, q_lift_HO_->angularDistance(q_HO));
  }
  [[nodiscard]] double since_lift_m() const { return since_lift_m_; }
  [[nodiscard]] double rotation_since_lift_rad() const { return rotation_since_lift_rad_; }
  [[nodiscard]] double since_hold_m() const { return since_hold_m_; }

 private:
  std::optional<Eigen::Vector3d> p_lift_H_;
  std::optional<Eigen::Vector3d> p_hold_H_;
  std::optional<Eigen::Quaterniond> q_lift_HO_;
  double rotation_since_lift_rad_ = 0.0;
  double since_lift_m_ = 0.0;
  double since_hold_m_ = 0.0;
};

}  // namespace griplab::experiments
