#pragma once
// Internal to engine/ (exposes Bullet types).
//
// Bullet's sequential-impulse solver clamps each of a contact's two friction impulses to
// [-mu N, mu N] on its own: the friction limit is a box, whose diagonal reaches sqrt(2) mu N,
// and at rest Bullet orients the box along the (noisy) relative velocity, so a static grasp
// can carry up to ~41 % more than Coulomb allows (SPEC §3.2). This solver runs Bullet's
// iteration and then projects every contact's friction pair onto the Coulomb cone
//   |f_t| = sqrt(f_1^2 + f_2^2) <= mu f_n,
// applying the correcting impulse to both bodies, so the last operation of each iteration
// leaves every contact inside the cone. A contact with no normal impulse keeps no friction
// (Bullet leaves its warm-started friction in place). `FrictionModel::box` keeps Bullet's
// behaviour, for measuring the difference.

#include "engine/friction_model.h"

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

namespace griplab::engine {

class ConeFrictionSolver final : public btSequentialImpulseConstraintSolver {
 public:
  explicit ConeFrictionSolver(FrictionModel model) : model_(model) {}

  /// Static/kinetic friction for the contacts of `body` (Bullet has one coefficient): a
  /// contact point whose bodies slide past each other faster than `sliding_speed_m_s` at the
  /// start of a step gets `kinetic_ratio` times its static pair coefficient for that step.
  void set_kinetic_friction(const btCollisionObject* body, double kinetic_ratio,
                            double sliding_speed_m_s) {
    kinetic_body_ = body;
    kinetic_ratio_ = kinetic_ratio;
    sliding_speed_m_s_ = sliding_speed_m_s;
  }

  btScalar solveGroup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                      int numManifolds, btTypedConstraint** constraints, int numConstraints,
                      const btContactSolverInfo& info, btIDebugDraw* debugDrawer,
                      btDispatcher* dispatcher) override;

 protected:
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifolds, int numManifolds,
                                btTypedConstraint** constraints, int numConstraints,
                                const btContactSolverInfo& info,
                                btIDebugDraw* debugDrawer) override;

 private:
  void project_friction_onto_cone();
  void switch_static_kinetic(btPersistentManifold** manifolds, int numManifolds) const;
  void apply_impulse(btSolverConstraint& row, btScalar delta);

  FrictionModel model_;
  const btCollisionObject* kinetic_body_ = nullptr;
  double kinetic_ratio_ = 1.0;
  double sliding_speed_m_s_ = 1e-3;
};

}  // namespace griplab::engine
