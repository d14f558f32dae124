#pragma once
// A receiver in a handover (issue "tactile synergy", syn_handover): a spring-damper attached to
// the object's centre of mass that pulls with a force ramp, as a person taking the object
// would. From `start_s` after the lift ends, the receiver's anchor a(t) moves from where the
// object is, p0, along a fixed direction u so that its nominal pull grows linearly to
// F = weights * m g over `ramp_s`, then stays:
//   F_nom(t) = F min(1, (t - start_s) / ramp_s),  a(t) = p0 + u F_nom(t) / k,
//   f_W = k (a - p) - c v   on the object, world axes (the damper against the object's motion).
// While the hand holds the object still (p = p0) the pull is F_nom(t) u exactly; once the hand
// lets go, the receiver holds the object (it sags by m g / k below the anchor).
//
// The direction u is `azimuth_rad` about world +z from +x, with `up` its world z component, so
// that draws of `up` uniform in [-1, 1] and of the azimuth uniform give directions uniform on
// the sphere. Its angle from gravity (world -z) is acos(-up): within 90 deg for up < 0.
// weights = 0: no receiver.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace griplab::experiments {

struct ObjectReceiver {
  double weights = 0.0;       ///< pull size in object weights (m g) [1]
  double up = 1.0;            ///< world z component of the pull's direction [1]
  double azimuth_rad = 0.0;   ///< pull direction about world z from +x [rad]
  double start_s = 0.5;       ///< after the end of the lift [s]
  double ramp_s = 1.0;        ///< rise time of the pull [s]
  double stiffness_N_per_m = 200.0;
  double damping_N_s_per_m = 5.0;

  [[nodiscard]] bool active() const { return weights > 0.0; }
  /// Unit vector of the pull, world axes.
  [[nodiscard]] Eigen::Vector3d direction_W() const;
  /// Angle between the pull and gravity (world -z) [rad].
  [[nodiscard]] double angle_from_gravity_rad() const;
  /// The nominal pull `since_start_s` after the pull started, for an object of weight
  /// `weight_N` [N]; 0 before the start.
  [[nodiscard]] double nominal_N(double since_start_s, double weight_N) const;
  /// Every bad field as "protocol.receiver_<key> = <value>: ..."; `after_lift_s` is how long
  /// the trial runs after the lift, which the pull must start within.
  [[nodiscard]] std::vector<std::string> validate(double after_lift_s) const;
};

/// The receiver of one trial: its anchor, from the object's position when the pull starts.
class ReceiverPull {
 public:
  ReceiverPull(const ObjectReceiver& receiver, double weight_N) : receiver_(receiver), weight_N_(weight_N) {}

  /// The force on the object `since_lift_end_s` after the lift ended, for the object's centre
  /// of mass at `p_W` moving at `v_W` [N]; zero before the pull.
  [[nodiscard]] Eigen::Vector3d force_W(double since_lift_end_s, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W);
  /// True from the first step of the pull on.
  [[nodiscard]] bool started() const { return started_; }

 private:
  const ObjectReceiver& receiver_;
  double weight_N_;
  bool started_ = false;
  Eigen::Vector3d p0_W_ = Eigen::Vector3d::Zero();
};

}  // namespace griplab::experiments
