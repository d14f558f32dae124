#pragma once
// Internal to engine/ (exposes Bullet types): the one set of Eigen <-> Bullet conversions of
// engine/robot/. Bullet is built with BT_USE_DOUBLE_PRECISION, so nothing is rounded.

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Geometry>

namespace griplab::engine::bt {

inline btVector3 to_bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btMatrix3x3 to_bt(const Eigen::Matrix3d& R) {
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
}

inline Eigen::Matrix3d to_eigen(const btMatrix3x3& b) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = b[r][c];
  }
  return R;
}

inline btQuaternion to_bt_quaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return {q.x(), q.y(), q.z(), q.w()};
}

inline btTransform to_bt(const Eigen::Isometry3d& T) {
  return btTransform(to_bt(Eigen::Matrix3d(T.linear())), to_bt(Eigen::Vector3d(T.translation())));
}

inline Eigen::Isometry3d to_eigen(const btTransform& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = to_eigen(T.getBasis());
  out.translation() = to_eigen(T.getOrigin());
  return out;
}

}  // namespace griplab::engine::bt
