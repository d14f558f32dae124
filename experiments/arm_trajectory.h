#pragma once
// The arm's path after the lift (the `transport` phase of trial_protocol.h): timed waypoints
// of the hand frame H, so an experiment can carry, shake, tilt and lower what it holds.
//
// Each waypoint is 7 numbers [t_s, x_m, y_m, z_m, roll_rad, pitch_rad, yaw_rad]:
//   t_s       time after the end of the lift, strictly increasing, > 0;
//   x, y, z   displacement of H's origin from its pose at the end of the lift, world axes W;
//   r, p, y   rotation of H from that pose, about H's origin, in world axes:
//             R_W = Rz(yaw) Ry(pitch) Rx(roll), so T_W_H(t) = [R_W(t) R_W_H0, p_W_H0 + d_W(t)].
// The path starts at the lifted pose (an implicit waypoint 0 at t = 0 with zero offsets) and
// moves between consecutive waypoints on a minimum-jerk profile, sigma(u) = 10u^3 - 15u^4 +
// 6u^5: position on the straight line, orientation on the great arc (slerp), velocity and
// acceleration zero at every waypoint. A segment of length L over T seconds peaks at
// 1.875 L / T in speed and 5.774 L / T^2 in acceleration. After the last waypoint the hand stays.

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace griplab::experiments {

/// Numbers per waypoint in the flat list of protocol.arm_waypoints.
inline constexpr int kArmWaypointFields = 7;
/// At most this many waypoints (a bound, so no file can make a trajectory allocate without end).
inline constexpr int kMaxArmWaypoints = 10000;
/// Largest displacement a waypoint may ask for, per axis [m].
inline constexpr double kMaxArmOffset_m = 5.0;

struct ArmWaypoint {
  double t_s = 0.0;
  Eigen::Vector3d d_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond R_W = Eigen::Quaterniond::Identity();
};

/// Every problem of a flat waypoint list, as "protocol.arm_waypoints: ..."; empty when valid.
[[nodiscard]] std::vector<std::string> validate_arm_waypoints(const std::vector<double>& flat);

class ArmTrajectory {
 public:
  ArmTrajectory() = default;
  /// From a list that validate_arm_waypoints accepts (throws std::invalid_argument otherwise).
  explicit ArmTrajectory(const std::vector<double>& flat);

  /// Time of the last waypoint; 0 for no waypoints [s].
  [[nodiscard]] double duration_s() const;
  [[nodiscard]] bool empty() const { return waypoints_.empty(); }
  /// The hand pose `t_s` after the lift, from the lifted pose T_W_H0.
  [[nodiscard]] Eigen::Isometry3d pose_W(double t_s, const Eigen::Isometry3d& T_W_H0) const;

 private:
  std::vector<ArmWaypoint> waypoints_;
};

/// The minimum-jerk blend 10u^3 - 15u^4 + 6u^5 of u clamped to [0, 1].
[[nodiscard]] double minimum_jerk(double u);

}  // namespace griplab::experiments
