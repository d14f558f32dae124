#pragma once
// An external push on the object after the lift (TacDexGrasp, Section 3: the controller "adapts
// to unexpected external disturbances"): a constant force of `force_N` on the object's centre of
// mass along a fixed world direction, from `start_s` after the lift ends for `duration_s`. The
// direction is `azimuth_rad` about world +z from +x and `elevation_rad` up from the horizontal,
// so that [random] draws of the two angles give a random direction. force_N = 0: no push.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace griplab::experiments {

struct ObjectPush {
  double force_N = 0.0;
  double start_s = 0.5;
  double duration_s = 0.2;
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;

  [[nodiscard]] bool active() const { return force_N > 0.0; }
  /// Unit vector of the push, world axes.
  [[nodiscard]] Eigen::Vector3d direction_W() const;
  /// The force on the object `since_lift_end_s` after the lift ended [N]; zero outside the push.
  [[nodiscard]] Eigen::Vector3d force_W(double since_lift_end_s) const;
  /// Every bad field as "protocol.push_<key> = <value>: ..."; `after_lift_s` is how long the
  /// trial runs after the lift (transport and hold), which the push must end within.
  [[nodiscard]] std::vector<std::string> validate(double after_lift_s) const;
};

}  // namespace griplab::experiments
