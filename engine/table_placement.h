#pragma once
// Internal to engine/ (exposes BulletObjectShape): where an object starts on the table.
//
// The shape frame O is first tilted by the smallest rotation that lays its resting face flat
// (resting_face.h; a scan's hull face is a few degrees off the mesh's xy plane), then yawed
// about world z; it is placed with its centre of mass above the world origin and the lowest
// point of the collision shape (with its convex margin: the surface Bullet collides) exactly on
// the table z = 0, so the object neither starts in the table nor drops. The world bounds are the
// exact extent of the rotated collision shape (its support points along the world axes), not
// the box of the rotated mesh bounds, which overestimates the width between the mesh axes.

#include "engine/bullet_object_shape.h"

#include <Eigen/Geometry>

namespace griplab::engine {

struct TablePlacement {
  Eigen::Isometry3d T_W_O = Eigen::Isometry3d::Identity();  ///< shape frame in the world
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();  ///< body (centre of mass) frame
  /// Bounds of the placed shape about the origin of O, in world axes (add
  /// T_W_O.translation() for world bounds): hi_W - lo_W is its exact world extent.
  Eigen::Vector3d lo_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi_W = Eigen::Vector3d::Zero();
};

[[nodiscard]] TablePlacement place_on_table(const BulletObjectShape& shape, double yaw_rad);

}  // namespace griplab::engine
