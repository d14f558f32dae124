#pragma once
// Internal to engine/ (takes Bullet types): the surface of a Bullet collision shape as ray-scene
// geometry (ray_scene.h), for the camera's mirror of a world (world_mirror.h) and for scenes
// that offer their objects' surfaces. Boxes and convex hulls as triangles (a hull through
// Bullet's convex hull of its points), spheres exact, cylinders as 48-sided prisms, compounds
// by their children, a plane as a 4 x 4 m square at its height. Collision margins are left out.

#include "engine/camera/ray_scene.h"

#include <BulletCollision/CollisionShapes/btCollisionShape.h>

#include <Eigen/Geometry>

namespace griplab::engine {

/// Appends `shape`'s surface placed at `T` (shape frame to the geometry's frame B) to `out`.
/// Throws std::invalid_argument naming a shape type it cannot draw.
void append_shape_surface(const btCollisionShape& shape, const Eigen::Isometry3d& T, RayBodyGeometry& out);

}  // namespace griplab::engine
