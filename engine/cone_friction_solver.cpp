#include "engine/cone_friction_solver.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

namespace griplab::engine {

btScalar ConeFrictionSolver::solveGroup(btCollisionObject** bodies, int numBodies,
                                        btPersistentManifold** manifolds, int numManifolds,
                                        btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debugDrawer,
                                        btDispatcher* dispatcher) {
  if (kinetic_body_ != nullptr) switch_static_kinetic(manifolds, numManifolds);
  return btSequentialImpulseConstraintSolver::solveGroup(bodies, numBodies, manifolds,
                                                         numManifolds, constraints, numConstraints,
                                                         info, debugDrawer, dispatcher);
}

void ConeFrictionSolver::switch_static_kinetic(btPersistentManifold** manifolds,
                                               int numManifolds) const {
  for (int i = 0; i < numManifolds; ++i) {
    btPersistentManifold* m = manifolds[i];
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    if (a != kinetic_body_ && b != kinetic_body_) continue;
    const btRigidBody* ra = btRigidBody::upcast(a);
    const btRigidBody* rb = btRigidBody::upcast(b);
    // Bullet's pair rule: the product of the two coefficients (capped at 10).
    const btScalar static_mu = btMin(a->getFriction() * b->getFriction(), btScalar(10));
    for (int k = 0; k < m->getNumContacts(); ++k) {
      btManifoldPoint& cp = m->getContactPoint(k);
      // Velocities at the start of the step: the previous step's solved state.
      btVector3 v(0, 0, 0);
      if (ra) v += ra->getVelocityInLocalPoint(cp.m_positionWorldOnA - ra->getCenterOfMassPosition());
      if (rb) v -= rb->getVelocityInLocalPoint(cp.m_positionWorldOnB - rb->getCenterOfMassPosition());
      const btVector3 tangential = v - cp.m_normalWorldOnB * v.dot(cp.m_normalWorldOnB);
      const bool sliding = tangential.length() > sliding_speed_m_s_;
      cp.m_combinedFriction = sliding ? static_mu * btScalar(kinetic_ratio_) : static_mu;
    }
  }
}

btScalar ConeFrictionSolver::solveSingleIteration(int iteration, btCollisionObject** bodies,
                                                  int numBodies,
                                                  btPersistentManifold** manifolds,
                                                  int numManifolds,
                                                  btTypedConstraint** constraints,
                                                  int numConstraints,
                                                  const btContactSolverInfo& info,
                                                  btIDebugDraw* debugDrawer) {
  const btScalar residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info,
      debugDrawer);
  if (model_ == FrictionModel::cone) project_friction_onto_cone();
  return residual;
}

void ConeFrictionSolver::apply_impulse(btSolverConstraint& row, btScalar delta) {
  row.m_appliedImpulse += delta;
  btSolverBody& a = m_tmpSolverBodyPool[row.m_solverBodyIdA];
  btSolverBody& b = m_tmpSolverBodyPool[row.m_solverBodyIdB];
  a.internalApplyImpulse(row.m_contactNormal1 * a.internalGetInvMass(), row.m_angularComponentA,
                         delta);
  b.internalApplyImpulse(row.m_contactNormal2 * b.internalGetInvMass(), row.m_angularComponentB,
                         delta);
}

void ConeFrictionSolver::project_friction_onto_cone() {
  // With SOLVER_USE_2_FRICTION_DIRECTIONS every contact owns two consecutive friction rows,
  // each pointing back to its contact row through m_frictionIndex.
  const int n = m_tmpSolverContactFrictionConstraintPool.size();
  for (int i = 0; i + 1 < n; i += 2) {
    btSolverConstraint& f1 = m_tmpSolverContactFrictionConstraintPool[i];
    btSolverConstraint& f2 = m_tmpSolverContactFrictionConstraintPool[i + 1];
    if (f1.m_frictionIndex != f2.m_frictionIndex) continue;  // not a pair: leave it alone
    const btScalar normal = m_tmpSolverContactConstraintPool[f1.m_frictionIndex].m_appliedImpulse;
    const btScalar limit = normal > 0 ? f1.m_friction * normal : btScalar(0);
    const btScalar t1 = f1.m_appliedImpulse;
    const btScalar t2 = f2.m_appliedImpulse;
    const btScalar magnitude = std::sqrt(t1 * t1 + t2 * t2);
    if (magnitude <= limit) continue;
    const btScalar scale = limit / magnitude;
    apply_impulse(f1, t1 * scale - t1);
    apply_impulse(f2, t2 * scale - t2);
  }
}

}  // namespace griplab::engine
