#pragma once
// Every body of a MultibodyWorld in a RayScene (ray_scene.h): the table, rigid objects and each
// link of an articulated hand, one ray body per collision object, built once from its Bullet
// collision shape and placed by its Bullet pose at every update().
//
// Surfaces as shape_surface.h draws them (triangles, exact spheres, 48-sided cylinders, the
// table plane as a 4 x 4 m square), without collision margins: the mirror is the shapes' core,
// within the world's margin (WorldSettings) of the surface Bullet collides.

#include "engine/camera/ray_scene.h"
#include "engine/robot/body_contact.h"
#include "engine/robot/multibody_world.h"

#include <span>
#include <vector>

namespace griplab::engine {

class WorldMirror final {
 public:
  /// Builds the mirror of every body in `world` now; throws std::invalid_argument naming a
  /// collision shape it cannot draw. `world` must outlive the mirror.
  explicit WorldMirror(const MultibodyWorld& world);
  /// The same without the bodies in `leave_out` (a camera that must not see the hand).
  WorldMirror(const MultibodyWorld& world, std::span<const BodyId> leave_out);

  /// Moves every ray body to its body's pose after the last step.
  void update();
  [[nodiscard]] RayScene& scene() { return scene_; }
  /// The world body behind ray body `ray_body`; an invalid BodyId for RayScene::kNoBody.
  [[nodiscard]] BodyId body_of(int ray_body) const;
  /// The ray body of `body`; RayScene::kNoBody if it is not mirrored.
  [[nodiscard]] int ray_body_of(BodyId body) const;

 private:
  const MultibodyWorld& world_;
  RayScene scene_;
  std::vector<BodyId> bodies_;  ///< by ray body
};

/// The surface the mirror draws for `body`, in the frame of its Bullet collision object (a
/// rigid body's centre-of-mass frame, a link collider's frame); throws as the constructor does.
[[nodiscard]] RayBodyGeometry collision_surface(const MultibodyWorld& world, BodyId body);
/// The pose of that frame after the last step.
[[nodiscard]] Eigen::Isometry3d collision_pose_W(const MultibodyWorld& world, BodyId body);

}  // namespace griplab::engine
