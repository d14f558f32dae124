#pragma once
// Internal to engine/ (exposes Bullet types): a RobotDescription as a floating-base
// btMultiBody with one collider per link.
//
// Frames: Bullet places each link's frame K at its centre of mass with its axes along the
// principal axes of inertia (Bullet takes a diagonal inertia). T_L_K[i] is that frame in
// the URDF link frame L of links[i]; links[0] is Bullet's base, links[i] Bullet's link i-1,
// whose parent joint is joints[i-1] (robot_description.h orders them so).
//
// Joint mapping (at zero joint position the child frame C = J, robot_description.h):
//   R_Kp_Kc(0)         = R_Kp_Lp  R_Lp_J  R_C_Kc            (rotParentToThis = its inverse)
//   axis               = R_Kc_C axis_J                          (in the child's K frame)
//   parent COM->pivot  = R_Kp_Lp (p_Lp_J - p_Lp_Kp)            (in the parent's K frame)
//   pivot->child COM   = R_Kc_C p_C_Kc                          (in the child's K frame)
// Bullet's revolute joint rotates the child by +q about the axis and its prismatic joint
// moves it by +q along it, as URDF does. Continuous joints are revolute joints without
// limits; fixed joints are Bullet fixed links.
//
// Collision: each link's elements go into one btCompoundShape in frame K (box, sphere,
// cylinder along z_C as URDF specifies, convex hull of a mesh). A link without elements gets
// a collider that collides with nothing, so every link takes part in Bullet's islands.

#include "engine/robot/link_collider.h"
#include "engine/robot/robot_description.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace griplab::engine {

struct BuiltMultibody {
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<LinkCollider>> colliders;   ///< per description link
  std::vector<std::unique_ptr<btCollisionShape>> shapes;  ///< compounds and their children
  std::vector<Eigen::Isometry3d> T_L_K;                   ///< per description link
  std::vector<bool> collides;  ///< false for links whose collider is only an island member
};

/// Builds the body (not yet in a world), base at `T_W_L0` (the root link frame in world) and
/// all joints at zero. `margin_m` is every convex child's collision margin. Colliders have
/// `mu` as their friction coefficient.
[[nodiscard]] BuiltMultibody build_multibody(const RobotDescription& robot,
                                             const Eigen::Isometry3d& T_W_L0, double margin_m,
                                             double mu);

/// Bullet link index of description link `link` (-1 for the root).
[[nodiscard]] inline int bullet_link(int link) { return link - 1; }

}  // namespace griplab::engine
