#include "experiments/object_push.h"

#include "engine/field_check.h"
#include "experiments/number_format.h"

#include <cmath>
#include <numbers>

namespace griplab::experiments {

Eigen::Vector3d ObjectPush::direction_W() const {
  return {std::cos(elevation_rad) * std::cos(azimuth_rad), std::cos(elevation_rad) * std::sin(azimuth_rad),
          std::sin(elevation_rad)};
}

Eigen::Vector3d ObjectPush::force_W(double since_lift_end_s) const {
  const bool on = active() && since_lift_end_s >= start_s && since_lift_end_s < start_s + duration_s;
  return on ? Eigen::Vector3d(force_N * direction_W()) : Eigen::Vector3d::Zero();
}

std::vector<std::string> ObjectPush::validate(double after_lift_s) const {
  engine::FieldCheck c("protocol");
  c.require(force_N >= 0.0 && force_N <= 1e3, "push_N", force_N, "must be in [0, 1000]");
  c.non_negative("push_start_s", start_s);
  c.positive("push_duration_s", duration_s);
  c.require(std::abs(azimuth_rad) <= 4.0 * std::numbers::pi, "push_azimuth_rad", azimuth_rad, "must be within +-4 pi");
  c.require(std::abs(elevation_rad) <= std::numbers::pi / 2.0, "push_elevation_rad", elevation_rad,
            "must be within +-pi/2");
  std::vector<std::string> problems = std::move(c).problems();
  if (active() && problems.empty() && start_s + duration_s > after_lift_s) {
    problems.push_back("protocol.push_start_s + push_duration_s = " + format_number(start_s + duration_s) +
                       " s: the push must end within the transport and hold after the lift (" +
                       format_number(after_lift_s) + " s)");
  }
  return problems;
}

}  // namespace griplab::experiments
