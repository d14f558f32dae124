#include "experiments/arm_trajectory.h"

#include "engine/rotation_rpy.h"
#include "experiments/number_format.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace griplab::experiments {
namespace {

constexpr double kMaxAngle_rad = 4.0 * 3.14159265358979323846;

}  // namespace

std::vector<std::string> validate_arm_waypoints(const std::vector<double>& flat) {
  const std::string key = "protocol.arm_waypoints";
  if (flat.size() % kArmWaypointFields != 0) {
    return {key + ": " + std::to_string(flat.size()) +
            " numbers: expected 7 per waypoint [t_s, x_m, y_m, z_m, roll_rad, pitch_rad, yaw_rad]"};
  }
  if (flat.size() / kArmWaypointFields > static_cast<std::size_t>(kMaxArmWaypoints)) {
    return {key + ": " + std::to_string(flat.size() / kArmWaypointFields) +
            " waypoints: at most " + std::to_string(kMaxArmWaypoints)};
  }
  std::vector<std::string> problems;
  double previous_t = 0.0;
  for (std::size_t i = 0; i < flat.size(); i += kArmWaypointFields) {
    const std::string where = key + " waypoint " + std::to_string(i / kArmWaypointFields + 1);
    const double t = flat[i];
    if (!(t > previous_t) || !std::isfinite(t)) {
      problems.push_back(where + ": t_s = " + format_number(t) +
                         ": must be finite and after the previous waypoint's " + format_number(previous_t));
    }
    previous_t = std::isfinite(t) ? std::max(previous_t, t) : previous_t;
    for (int a = 1; a <= 3; ++a) {
      if (!(std::abs(flat[i + a]) <= kMaxArmOffset_m)) {
        problems.push_back(where + ": offset " + format_number(flat[i + a]) + " m: must be within +-" +
                           format_number(kMaxArmOffset_m) + " m");
      }
    }
    for (int a = 4; a <= 6; ++a) {
      if (!(std::abs(flat[i + a]) <= kMaxAngle_rad)) {
        problems.push_back(where + ": angle " + format_number(flat[i + a]) + " rad: must be within +-4 pi");
      }
    }
  }
  return problems;
}

ArmTrajectory::ArmTrajectory(const std::vector<double>& flat) {
  if (!validate_arm_waypoints(flat).empty()) throw std::invalid_argument("invalid arm waypoints");
  for (std::size_t i = 0; i < flat.size(); i += kArmWaypointFields) {
    ArmWaypoint w;
    w.t_s = flat[i];
    w.d_W = Eigen::Vector3d(flat[i + 1], flat[i + 2], flat[i + 3]);
    w.R_W = engine::rotation_from_rpy(flat[i + 4], flat[i + 5], flat[i + 6]);
    waypoints_.push_back(w);
  }
}

double ArmTrajectory::duration_s() const { return waypoints_.empty() ? 0.0 : waypoints_.back().t_s; }

Eigen::Isometry3d ArmTrajectory::pose_W(double t_s, const Eigen::Isometry3d& T_W_H0) const {
  if (waypoints_.empty()) return T_W_H0;
  ArmWaypoint from;  // the implicit start: the lifted pose
  ArmWaypoint to = from;
  for (const ArmWaypoint& w : waypoints_) {
    to = w;
    if (t_s < w.t_s) break;
    from = w;
  }
  const double span_s = to.t_s - from.t_s;
  const double s = span_s > 0.0 ? minimum_jerk((t_s - from.t_s) / span_s) : 1.0;
  Eigen::Isometry3d T_W_H = Eigen::Isometry3d::Identity();
  T_W_H.linear() = from.R_W.slerp(s, to.R_W).toRotationMatrix() * T_W_H0.linear();
  T_W_H.translation() = T_W_H0.translation() + from.d_W + s * (to.d_W - from.d_W);
  return T_W_H;
}

double minimum_jerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

}  // namespace griplab::experiments
