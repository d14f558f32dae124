#pragma once
// Internal to engine/: turns an ObjectSpec into a Bullet collision shape with its mass
// properties. Included only by engine .cpp files (it exposes Bullet types).

#include "engine/object_spec.h"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace griplab::engine {

/// A collision shape whose frame is the object's principal body frame B (origin at the
/// centre of mass, axes along the principal axes of inertia), and how it sits in the
/// object's own shape frame O (mesh file frame, or the primitive's centre).
struct BulletObjectShape {
  std::unique_ptr<btCompoundShape> compound;          ///< children placed in frame B
  std::vector<std::unique_ptr<btCollisionShape>> children;
  Eigen::Isometry3d T_O_B = Eigen::Isometry3d::Identity();  ///< body frame in shape frame
  Eigen::Vector3d principal_inertia_kgm2 = Eigen::Vector3d::Ones();
  double volume_m3 = 0.0;
  std::vector<Eigen::Vector3d> surface_points_O;  ///< mesh vertices (empty for primitives)
  std::size_t triangles = 0;                       ///< of the mesh (0 for primitives)
  /// Outward normal, in O, of the face the object rests on: for a convex-hull mesh its full
  /// hull's resting face (resting_face.h; kept in the collision hull); -z otherwise.
  Eigen::Vector3d rest_normal_O = -Eigen::Vector3d::UnitZ();
};

/// The point of the collision shape farthest along `dir_O` (shape frame O; need not be unit),
/// over all children and including each child's collision margin: the surface Bullet
/// actually collides with (for boxes and cylinders the margin lies inside the given size; for
/// hulls it inflates them by the margin).
[[nodiscard]] Eigen::Vector3d support_point_O(const BulletObjectShape& shape,
                                              const Eigen::Vector3d& dir_O);

/// Builds the shape; throws InputError for unusable meshes. `margin_m` is the collision
/// margin given to every convex child.
[[nodiscard]] BulletObjectShape build_object_shape(const ObjectSpec& spec, double margin_m);

}  // namespace griplab::engine
