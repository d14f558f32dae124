#pragma once
// Fixed-axis roll, pitch, yaw (the URDF convention), R = Rz(yaw) Ry(pitch) Rx(roll): the one
// place the convention is written (hand cards, the palm-pose override, arm waypoints).

#include <Eigen/Geometry>

namespace griplab::engine {

[[nodiscard]] inline Eigen::Quaterniond rotation_from_rpy(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

}  // namespace griplab::engine
