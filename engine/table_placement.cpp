#include "engine/table_placement.h"

#include "engine/resting_face.h"

namespace griplab::engine {

TablePlacement place_on_table(const BulletObjectShape& shape, double yaw_rad) {
  TablePlacement p;
  const Eigen::Matrix3d R_tilt = levelling_rotation(shape.rest_normal_O);
  p.T_W_O.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).matrix() * R_tilt;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d e_O = p.T_W_O.linear().transpose() * Eigen::Vector3d::Unit(axis);
    p.hi_W[axis] = (p.T_W_O.linear() * support_point_O(shape, e_O))[axis];
    p.lo_W[axis] = (p.T_W_O.linear() * support_point_O(shape, -e_O))[axis];
  }
  const Eigen::Vector3d com_rot = p.T_W_O.linear() * shape.T_O_B.translation();
  p.T_W_O.translation() = Eigen::Vector3d(-com_rot.x(), -com_rot.y(), -p.lo_W.z());
  p.T_W_B = p.T_W_O * shape.T_O_B;
  return p;
}

}  // namespace griplab::engine
