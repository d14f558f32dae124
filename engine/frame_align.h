#pragma once
// The rotation that turns one pair of directions onto another: `u` exactly onto `u_target`,
// and within that freedom `v` as close as possible to `v_target` (both pairs completed to
// right-handed bases by Gram-Schmidt and a cross product). Used to place a hand frame from a
// grasp axis and an "up" direction.

#include <Eigen/Core>

namespace griplab::engine {

/// R with R u/|u| = u_target/|u_target| and R v nearest v_target. Neither pair may be parallel.
[[nodiscard]] inline Eigen::Matrix3d align(const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                                           const Eigen::Vector3d& u_target, const Eigen::Vector3d& v_target) {
  const auto frame = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    Eigen::Matrix3d F;
    F.col(0) = a.normalized();
    F.col(1) = (b - b.dot(F.col(0)) * F.col(0)).normalized();
    F.col(2) = F.col(0).cross(F.col(1));
    return F;
  };
  return frame(u_target, v_target) * frame(u, v).transpose();
}

}  // namespace griplab::engine
