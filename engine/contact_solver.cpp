#include "engine/contact_solver.h"

#include "engine/contact_patch.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

namespace griplab::engine {
namespace {

/// Under the cone model a patch's points carry friction up to this multiple of mu times
/// their own normal impulse; the patch projection then enforces the patch's limit. The slack
/// lets the points share the patch's friction however the solver spreads its normal impulse.
constexpr double kPatchPointSlack = 10.0;
/// Bound on any pad's twist arm, for the limit of Bullet's spinning row under the cone model
/// (the projection enforces the actual arm) [m].
constexpr double kMaxTwistArm_m = 0.05;

/// Tangential speed of body 0 relative to body 1 at a contact point, from the bodies'
/// velocities at the start of the step (the previous step's solved state) [m/s].
double tangential_speed(const btManifoldPoint& cp, const btCollisionObject* a,
                        const btCollisionObject* b) {
  const btRigidBody* ra = btRigidBody::upcast(a);
  const btRigidBody* rb = btRigidBody::upcast(b);
  btVector3 v(0, 0, 0);
  if (ra) v += ra->getVelocityInLocalPoint(cp.m_positionWorldOnA - ra->getCenterOfMassPosition());
  if (rb) v -= rb->getVelocityInLocalPoint(cp.m_positionWorldOnB - rb->getCenterOfMassPosition());
  return (v - cp.m_normalWorldOnB * v.dot(cp.m_normalWorldOnB)).length();
}

}  // namespace

void ContactSolver::set_pair(const btCollisionObject* a, const btCollisionObject* b,
                             const ContactPairMaterial& material) {
  for (Pair& p : pairs_) {
    if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) {
      p.material = material;
      return;
    }
  }
  pairs_.push_back({a, b, material});
}

const ContactPairMaterial& ContactSolver::material_of(const btPersistentManifold& m) const {
  for (const Pair& p : pairs_) {
    if ((p.a == m.getBody0() && p.b == m.getBody1()) ||
        (p.a == m.getBody1() && p.b == m.getBody0())) {
      return p.material;
    }
  }
  return default_;
}

double ContactSolver::pair_coefficient(const btPersistentManifold& m,
                                       const ContactPairMaterial& material) const {
  for (int k = 0; k < m.getNumContacts(); ++k) {
    if (tangential_speed(m.getContactPoint(k), m.getBody0(), m.getBody1()) > sliding_speed_m_s_) {
      return material.mu_kinetic;
    }
  }
  return material.mu;
}

void ContactSolver::convertContacts(btPersistentManifold** manifolds, int numManifolds,
                                    const btContactSolverInfo& info) {
  patches_.clear();
  for (int i = 0; i < numManifolds; ++i) {
    btPersistentManifold* m = manifolds[i];
    const ContactPairMaterial& material = material_of(*m);
    if (material.patch) {
      convert_patch(m, material, pair_coefficient(*m, material), info);
      continue;
    }
    for (int k = 0; k < m->getNumContacts(); ++k) {
      btManifoldPoint& cp = m->getContactPoint(k);
      const bool sliding = tangential_speed(cp, m->getBody0(), m->getBody1()) > sliding_speed_m_s_;
      cp.m_combinedFriction = sliding ? material.mu_kinetic : material.mu;
      cp.m_combinedRollingFriction = material.rolling_m;
      cp.m_combinedSpinningFriction = 0.0;
    }
    convertContact(m, info);
  }
  friction_in_patch_.assign(static_cast<std::size_t>(m_tmpSolverContactFrictionConstraintPool.size()), 0);
  for (const Patch& p : patches_) {
    for (int j = 0; j < 2 * p.points; ++j) {
      friction_in_patch_[static_cast<std::size_t>(p.first_friction + j)] = 1;
    }
  }
}

void ContactSolver::convert_patch(btPersistentManifold* m, const ContactPairMaterial& material,
                                  double mu, const btContactSolverInfo& info) {
  Patch patch;
  patch.first_contact = m_tmpSolverContactConstraintPool.size();
  patch.first_friction = m_tmpSolverContactFrictionConstraintPool.size();
  patch.mu = mu;
  patch.material = &material;
  const int first_rolling = m_tmpSolverContactRollingFrictionConstraintPool.size();
  // The patch as it was at the end of the last step: centre of pressure, twist arm, and how
  // body 0 slid over body 1 there (translation at the centre, rotation about the normal).
  double spin = 0.0;
  if (m->getNumContacts() > 0) {
    double normal = 0.0;
    btVector3 centre(0, 0, 0);
    btVector3 centroid(0, 0, 0);
    points_.clear();
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& cp = m->getContactPoint(k);
      normal += cp.m_appliedImpulse;
      centre += cp.m_positionWorldOnB * cp.m_appliedImpulse;
      centroid += cp.m_positionWorldOnB;
      points_.push_back(cp.m_positionWorldOnB);
    }
    centre = normal > 0.0 ? centre / normal : centroid / btScalar(m->getNumContacts());
    const btVector3 n = m->getContactPoint(0).m_normalWorldOnB;
    const double arm = twist_arm_m(material, n, centre, normal / info.m_timeStep);
    patch.arm_m = arm;
    // Box model: Bullet's clamps, with this arm on its spinning row. Cone model: slack
    // limits; the projection enforces the patch's limit.
    spin = mu * arm;
    const btRigidBody* a = btRigidBody::upcast(m->getBody0());
    const btRigidBody* b = btRigidBody::upcast(m->getBody1());
    btVector3 v(0, 0, 0);
    btVector3 w(0, 0, 0);
    if (a) v += a->getVelocityInLocalPoint(centre - a->getCenterOfMassPosition());
    if (b) v -= b->getVelocityInLocalPoint(centre - b->getCenterOfMassPosition());
    if (a) w += a->getAngularVelocity();
    if (b) w -= b->getAngularVelocity();
    const btVector3 v_t = v - n * v.dot(n);
    patch.sliding = v_t.length() + std::abs(w.dot(n)) * arm > sliding_speed_m_s_;
  }
  for (int k = 0; k < m->getNumContacts(); ++k) {
    btManifoldPoint& cp = m->getContactPoint(k);
    cp.m_combinedFriction = model_ == FrictionModel::cone ? kPatchPointSlack * mu : mu;
    cp.m_combinedRollingFriction = material.rolling_m;
    cp.m_combinedSpinningFriction =
        model_ == FrictionModel::cone ? kPatchPointSlack * mu * kMaxTwistArm_m : spin;
  }
  convertContact(m, info);
  patch.points = m_tmpSolverContactConstraintPool.size() - patch.first_contact;
  if (m_tmpSolverContactRollingFrictionConstraintPool.size() > first_rolling) {
    patch.spin_row = first_rolling;  // Bullet adds the twisting row before the rolling rows
  }
  if (patch.points > 0 && model_ == FrictionModel::cone) patches_.push_back(patch);
}

double ContactSolver::twist_arm_m(const ContactPairMaterial& material, const btVector3& n_W,
                                  const btVector3& centre_W, double normal_N) {
  btVector3 u;
  btVector3 v;
  btPlaneSpace1(n_W, u, v);
  points_2d_.clear();
  for (const btVector3& p : points_) {
    const btVector3 r = p - centre_W;
    points_2d_.emplace_back(r.dot(u), r.dot(v));
  }
  const double geometric = uniform_patch_twist_arm_m(points_2d_, Eigen::Vector2d::Zero());
  const double hertz =
      hertz_twist_arm_m(normal_N, material.curvature_radius_m, material.modulus_eff_Pa);
  return std::max(geometric, hertz);
}

btScalar ContactSolver::solveSingleIteration(int iteration, btCollisionObject** bodies,
                                             int numBodies, btPersistentManifold** manifolds,
                                             int numManifolds, btTypedConstraint** constraints,
                                             int numConstraints, const btContactSolverInfo& info,
                                             btIDebugDraw* debugDrawer) {
  const btScalar residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info,
      debugDrawer);
  if (model_ == FrictionModel::cone) {
    for (const Patch& p : patches_) project_patch(p);
    project_point_cones();
  }
  return residual;
}

void ContactSolver::apply_impulse(btSolverConstraint& row, btScalar delta) {
  row.m_appliedImpulse += delta;
  btSolverBody& a = m_tmpSolverBodyPool[row.m_solverBodyIdA];
  btSolverBody& b = m_tmpSolverBodyPool[row.m_solverBodyIdB];
  a.internalApplyImpulse(row.m_contactNormal1 * a.internalGetInvMass(), row.m_angularComponentA,
                         delta);
  b.internalApplyImpulse(row.m_contactNormal2 * b.internalGetInvMass(), row.m_angularComponentB,
                         delta);
}

ContactSolver::PatchWrench ContactSolver::wrench_of(const Patch& patch) {
  PatchWrench w;
  for (int i = 0; i < patch.points; ++i) {
    const btSolverConstraint& row = m_tmpSolverContactConstraintPool[patch.first_contact + i];
    w.normal += row.m_appliedImpulse;
    w.centre += contact_point(patch, i).m_positionWorldOnB * row.m_appliedImpulse;
  }
  if (!(w.normal > 0.0)) return w;
  w.centre /= w.normal;
  w.n = contact_point(patch, 0).m_normalWorldOnB;
  if (patch.spin_row >= 0) {  // Bullet's spinning row: its torque on A is -impulse n
    w.twist = -m_tmpSolverContactRollingFrictionConstraintPool[patch.spin_row].m_appliedImpulse;
  }
  for (int i = 0; i < patch.points; ++i) {
    const btVector3 f = friction_impulse(patch, i);
    w.tangential += f;
    w.twist += (contact_point(patch, i).m_positionWorldOnB - w.centre).cross(f).dot(w.n);
  }
  return w;
}

void ContactSolver::project_patch(const Patch& patch) {
  const PatchWrench w = wrench_of(patch);
  btSolverConstraint* spin =
      patch.spin_row >= 0 ? &m_tmpSolverContactRollingFrictionConstraintPool[patch.spin_row]
                          : nullptr;
  if (!(w.normal > 0.0)) {  // no normal impulse: no friction
    set_patch_friction(patch, btVector3(0, 0, 0), 0.0, w.centre, 0.0);
    return;
  }
  const double force_limit = patch.mu * w.normal;
  const double torque_limit = force_limit * patch.arm_m;
  double load2 = w.tangential.length2() / (force_limit * force_limit);
  if (torque_limit > 0.0) load2 += w.twist * w.twist / (torque_limit * torque_limit);
  const bool spin_allowed = torque_limit > 0.0 || !spin;
  if (load2 <= 1.0 && spin_allowed) return;  // the solver's wrench sticks within the limit
  if (patch.sliding) {
    // A sliding patch: its tangential impulse onto the cone, at the solver's direction, and
    // its twist onto what the limit surface leaves at that load. The solver parks a twist in
    // the loop object - pad - hand - pad (equal and opposite on the two pads), which would
    // otherwise take friction from the slide: a slide without twist gets exactly mu N.
    const double t = w.tangential.length();
    const double t_scale = t > force_limit ? force_limit / t : 1.0;
    const double used = std::min(1.0, t * t_scale / force_limit);
    const double twist_limit = torque_limit * std::sqrt(std::max(0.0, 1.0 - used * used));
    const double kept = std::abs(w.twist) > twist_limit ? std::copysign(twist_limit, w.twist) : w.twist;
    set_patch_friction(patch, w.tangential * btScalar(t_scale), kept, w.centre, w.normal);
    return;
  }
  // Sticking until now: the solver's wrench scaled back onto the surface. A patch without a
  // twist arm (a point contact on a rigid pad) carries no twisting torque.
  const btScalar scale = load2 > 1.0 ? btScalar(1.0 / std::sqrt(load2)) : btScalar(1);
  if (scale != btScalar(1)) {
    for (int j = 0; j < 2 * patch.points; ++j) {
      btSolverConstraint& row = m_tmpSolverContactFrictionConstraintPool[patch.first_friction + j];
      apply_impulse(row, row.m_appliedImpulse * (scale - 1));
    }
  }
  if (spin) apply_impulse(*spin, spin->m_appliedImpulse * ((torque_limit > 0.0 ? scale : 0) - 1));
}

void ContactSolver::set_patch_friction(const Patch& patch, const btVector3& tangential,
                                       double twist, const btVector3& centre, double normal) {
  // The tangential impulse spread over the points in proportion to their normal impulse;
  // the twist on Bullet's spinning row, or, without one, as a rotation field over the points.
  btSolverConstraint* spin =
      patch.spin_row >= 0 ? &m_tmpSolverContactRollingFrictionConstraintPool[patch.spin_row]
                          : nullptr;
  const btVector3 n = contact_point(patch, 0).m_normalWorldOnB;
  double field = 0.0;  // twist per unit of the field k n x (p_i - c) share_i
  if (!spin && normal > 0.0) {
    double inertia = 0.0;
    for (int i = 0; i < patch.points; ++i) {
      const double share = m_tmpSolverContactConstraintPool[patch.first_contact + i].m_appliedImpulse / normal;
      const btVector3 r = contact_point(patch, i).m_positionWorldOnB - centre;
      inertia += share * (r - n * r.dot(n)).length2();
    }
    field = inertia > 0.0 ? twist / inertia : 0.0;
  }
  for (int i = 0; i < patch.points; ++i) {
    const double share =
        normal > 0.0 ? m_tmpSolverContactConstraintPool[patch.first_contact + i].m_appliedImpulse / normal : 0.0;
    const btVector3 r = contact_point(patch, i).m_positionWorldOnB - centre;
    const btVector3 target = (tangential + n.cross(r) * btScalar(field)) * btScalar(share);
    for (int d = 0; d < 2; ++d) {
      btSolverConstraint& row = m_tmpSolverContactFrictionConstraintPool[patch.first_friction + 2 * i + d];
      apply_impulse(row, target.dot(row.m_contactNormal1) - row.m_appliedImpulse);
    }
  }
  if (spin) apply_impulse(*spin, btScalar(-twist) - spin->m_appliedImpulse);
}

const btManifoldPoint& ContactSolver::contact_point(const Patch& patch, int i) const {
  return *static_cast<const btManifoldPoint*>(
      m_tmpSolverContactConstraintPool[patch.first_contact + i].m_originalContactPoint);
}

btVector3 ContactSolver::friction_impulse(const Patch& patch, int i) const {
  const btSolverConstraint& f1 = m_tmpSolverContactFrictionConstraintPool[patch.first_friction + 2 * i];
  const btSolverConstraint& f2 = m_tmpSolverContactFrictionConstraintPool[patch.first_friction + 2 * i + 1];
  return f1.m_contactNormal1 * f1.m_appliedImpulse + f2.m_contactNormal1 * f2.m_appliedImpulse;
}

void ContactSolver::project_point_cones() {
  // With SOLVER_USE_2_FRICTION_DIRECTIONS every contact owns two consecutive friction rows,
  // each pointing back to its contact row through m_frictionIndex.
  const int n = m_tmpSolverContactFrictionConstraintPool.size();
  for (int i = 0; i + 1 < n; i += 2) {
    if (friction_in_patch_[static_cast<std::size_t>(i)]) continue;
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
