#include "experiments/object_receiver.h"

#include "engine/field_check.h"
#include "experiments/number_format.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace griplab::experiments {

Eigen::Vector3d ObjectReceiver::direction_W() const {
  const double horizontal = std::sqrt(std::max(0.0, 1.0 - up * up));
  return {horizontal * std::cos(azimuth_rad), horizontal * std::sin(azimuth_rad), up};
}

double ObjectReceiver::angle_from_gravity_rad() const { return std::acos(std::clamp(-up, -1.0, 1.0)); }

double ObjectReceiver::nominal_N(double since_start_s, double weight_N) const {
  if (!active() || since_start_s < 0.0) return 0.0;
  return weights * weight_N * std::min(1.0, since_start_s / ramp_s);
}

std::vector<std::string> ObjectReceiver::validate(double after_lift_s) const {
  engine::FieldCheck c("protocol");
  c.require(weights >= 0.0 && weights <= 100.0, "receiver_weights", weights, "must be in [0, 100]");
  c.require(up >= -1.0 && up <= 1.0, "receiver_up", up, "must be in [-1, 1]");
  c.require(std::abs(azimuth_rad) <= 4.0 * std::numbers::pi, "receiver_azimuth_rad", azimuth_rad,
            "must be within +-4 pi");
  c.non_negative("receiver_start_s", start_s);
  c.positive("receiver_ramp_s", ramp_s);
  c.require(stiffness_N_per_m >= 1.0 && stiffness_N_per_m <= 1e5, "receiver_stiffness_N_per_m", stiffness_N_per_m,
            "must be in [1, 1e5]");
  c.require(damping_N_s_per_m >= 0.0 && damping_N_s_per_m <= 1e3, "receiver_damping_N_s_per_m", damping_N_s_per_m,
            "must be in [0, 1000]");
  std::vector<std::string> problems = std::move(c).problems();
  if (active() && problems.empty() && start_s >= after_lift_s) {
    problems.push_back("protocol.receiver_start_s = " + format_number(start_s) +
                       " s: the pull must start within the transport and hold after the lift (" +
                       format_number(after_lift_s) + " s)");
  }
  return problems;
}

Eigen::Vector3d ReceiverPull::force_W(double since_lift_end_s, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W) {
  const double since_start_s = since_lift_end_s - receiver_.start_s;
  if (!receiver_.active() || since_start_s < 0.0) return Eigen::Vector3d::Zero();
  if (!started_) {
    started_ = true;
    p0_W_ = p_W;
  }
  const double k = receiver_.stiffness_N_per_m;
  const Eigen::Vector3d u_W = receiver_.direction_W();
  const Eigen::Vector3d a_W = p0_W_ + u_W * (receiver_.nominal_N(since_start_s, weight_N_) / k);
  return k * (a_W - p_W) - receiver_.damping_N_s_per_m * v_W;
}

}  // namespace griplab::experiments
