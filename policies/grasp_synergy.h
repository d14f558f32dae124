#pragma once
// A grasp synergy: one hand posture per grasp size, so that a controller can command a whole
// hand with one number (the tactile synergy controller, tactile_synergy.h).
//
// The grasp size g is the distance between the thumb's and the index finger's fingertip sensor
// origins [m] (the T frames of observation.h). The paper the controller comes from
// (`../shared/papers/tactile_synergy_grasp_release.txt`) draws postures from a CVAE
// conditioned on grasp type and size; here the postures are a table, one per grasp type,
// solved beforehand on the hand's own kinematics (engine/robot/grasp_synergy_ik.h), so that the
// posture at size g puts the two fingertips g apart. Between samples the posture is
// interpolated linearly in joint space; outside the table's range it is the nearest end's.
//
// `sensors` are the tactile sensors the grasp type presses with (the thumb, the index finger
// and the fingers that follow it), in the hand's sensor order.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace griplab::policies {

struct SynergySample {
  double size_m = 0.0;  ///< thumb-index fingertip distance at this posture [m]
  Eigen::VectorXd q;    ///< the posture, the hand's joint order [rad]
};

class GraspSynergy {
 public:
  /// `samples` in strictly increasing size, at least two, every posture of one length;
  /// `sensors` non-empty, each >= 0. Throws std::invalid_argument otherwise.
  GraspSynergy(std::string type, std::vector<SynergySample> samples, std::vector<int> sensors);

  /// The posture at grasp size `size_m`, clamped to [min_size_m, max_size_m].
  [[nodiscard]] Eigen::VectorXd posture(double size_m) const;
  [[nodiscard]] double min_size_m() const { return samples_.front().size_m; }
  [[nodiscard]] double max_size_m() const { return samples_.back().size_m; }
  [[nodiscard]] const std::vector<SynergySample>& samples() const { return samples_; }
  [[nodiscard]] const std::vector<int>& sensors() const { return sensors_; }
  [[nodiscard]] const std::string& type() const { return type_; }
  [[nodiscard]] int joint_count() const { return static_cast<int>(samples_.front().q.size()); }

 private:
  std::string type_;
  std::vector<SynergySample> samples_;
  std::vector<int> sensors_;
};

}  // namespace griplab::policies
