#pragma once
// A Bullet world for articulated hands (Featherstone multibodies) and rigid objects: a
// btMultiBodyDynamicsWorld stepped at the fixed step of WorldSettings, with a static table
// plane at z = 0 (SPEC §2: world z up). Bullet stays in the implementation; callers see body
// ids and value structs (body_contact.h).
//
// Contacts and friction (Bullet 3.24, read from btMultiBodyConstraintSolver.cpp):
// - Every contact point gets a normal row and two friction rows along directions built from
//   the normal alone (btPlaneSpace1), so they do not follow the noisy sliding velocity.
// - A contact with a multibody link (hand-object, hand-table, link-link) uses the friction
//   cone when `friction_model` is `cone`: each solver iteration projects the two friction
//   impulses radially onto the disc |f_t| <= mu f_n (resolveConeFrictionConstraintRows), an
//   exact isotropic Coulomb bound (no box corners, so diagonal pulls slip at the same force);
//   `box` clamps each direction separately (SOLVER_DISABLE_IMPLICIT_CONE_FRICTION). A contact
//   between two rigid bodies (object-table) always uses the box: Bullet's rigid solver has no
//   cone. Static friction is Coulomb's up to the solver's convergence (projected Gauss-Seidel,
//   `solver_iterations` sweeps); there is no separate kinetic coefficient. Measured
//   (tests/engine/articulated_hand_test.cpp, FrictionIsACone...): a box on a link pulled along
//   the diagonal of the friction directions sticks at 0.9 mu N and slides at 1.1 mu N as
//   (F - mu N)/m says (0.6 %); on the table the same box sticks at 1.1 mu N (box corner at
//   sqrt(2) mu N).
// - Multibody contacts have no split impulse in Bullet 3.24: their position correction
//   (Baumgarte, factor world.split_impulse_erp) is part of the impulse the forces are read
//   from (SPEC §3.4), exact at rest once the penetration has settled. Rigid-rigid contacts
//   use split impulse as world.split_impulse says.
// - The friction coefficient of a pair is Bullet's product of the two bodies' coefficients,
//   unless set_pair_friction gives the pair's value exactly (SPEC §3.3).

#include "engine/robot/body_contact.h"
#include "engine/world_settings.h"

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace griplab::engine {

/// A rigid box; its frame B is at the box centre (its centre of mass), axes along its edges.
struct RigidBoxSpec {
  Eigen::Vector3d size_m = Eigen::Vector3d::Constant(0.05);  ///< full extents along x_B, y_B, z_B
  double mass_kg = 0.1;
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();  ///< initial pose
  double mu = 0.5;  ///< the box's friction coefficient (see set_pair_friction)
};

class MultibodyWorld final {
 public:
  /// Throws InputError naming every bad field of `settings`.
  explicit MultibodyWorld(const WorldSettings& settings);
  ~MultibodyWorld();
  MultibodyWorld(const MultibodyWorld&) = delete;
  MultibodyWorld& operator=(const MultibodyWorld&) = delete;

  /// The static table plane z = 0 (friction coefficient 1, so by the product rule a body's
  /// own coefficient is its coefficient against the table).
  [[nodiscard]] BodyId table() const;
  /// Adds a dynamic box. Throws std::invalid_argument for a non-positive size or mass.
  BodyId add_box(const RigidBoxSpec& spec);
  /// The friction coefficient of every contact between `a` and `b`, replacing the product.
  void set_pair_friction(BodyId a, BodyId b, double mu);

  /// A force on a rigid body's centre of mass during the next step only, world frame [N].
  void apply_rigid_force(BodyId body, const Eigen::Vector3d& f_W);

  /// Advances one fixed step: hands apply their commands, then Bullet steps.
  void step();
  [[nodiscard]] double time_s() const;
  [[nodiscard]] double time_step_s() const;
  [[nodiscard]] const WorldSettings& settings() const;

  /// Pose and centre-of-mass velocity of a rigid body (box or table). Throws
  /// std::invalid_argument for an id that is not a rigid body of this world.
  [[nodiscard]] Eigen::Isometry3d rigid_pose_W(BodyId body) const;
  [[nodiscard]] Eigen::Vector3d rigid_velocity_W(BodyId body) const;

  /// The contacts of `body` with every other body after the last step (body_contact.h for
  /// signs): points with a positive normal force or a penetration. `out` is cleared and
  /// refilled, so a caller that keeps it allocates nothing per step.
  void contacts(BodyId body, std::vector<BodyContact>& out) const;

  /// Wall time spent inside Bullet's stepSimulation since construction [s].
  [[nodiscard]] double bullet_wall_s() const;

  /// Engine-internal: the Bullet side (multibody_world_internal.h).
  struct Impl;
  [[nodiscard]] Impl& internals() { return *impl_; }
  [[nodiscard]] const Impl& internals() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace griplab::engine
