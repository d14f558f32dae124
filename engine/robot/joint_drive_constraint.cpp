#include "engine/robot/joint_drive_constraint.h"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <limits>

namespace griplab::engine {
namespace {

// Bound of the rows that have none (damping) [N m s]: far above any impulse of a hand.
constexpr double kUnboundedImpulse = 1e9;

}  // namespace

JointDriveConstraint::JointDriveConstraint(btMultiBody* body, int link)
    : btMultiBodyConstraint(body, nullptr, link, -1, kRows, /*isUnilateral=*/false,
                            MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
  finalizeMultiDof();
}

void JointDriveConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  const int dof = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  for (int row = 0; row < kRows; ++row) jacobianA(row)[dof] = 1.0;
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointDriveConstraint::getIslandIdA() const {
  const btMultiBodyLinkCollider* c = m_bodyA->getLink(m_linkA).m_collider;
  return c != nullptr ? c->getIslandTag() : -1;
}

int JointDriveConstraint::getIslandIdB() const { return getIslandIdA(); }

double JointDriveConstraint::row_effort(Row row, double dt_s) {
  return emitted_[row] ? getAppliedImpulse(row) / dt_s : 0.0;
}

void JointDriveConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                btMultiBodyJacobianData& data,
                                                const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const double dt = info.m_timeStep;
  const double q = m_bodyA->getJointPos(m_linkA);
  const JointDriveParams& p = params;
  for (bool& e : emitted_) e = false;
  const double servo_gain = p.kp * dt + p.kd;  // N m s/rad
  if (p.servo_on && servo_gain > 0.0 && p.effort > 0.0) {
    const double v_target = (p.kp * (p.q_target - q) + p.kd * p.qd_target) / servo_gain;
    add_row(rows, data, info, kServo, v_target, 1.0 / (dt * servo_gain), -p.effort * dt,
            p.effort * dt);
  }
  if (p.damping > 0.0) {
    add_row(rows, data, info, kDamping, 0.0, 1.0 / (dt * p.damping), -kUnboundedImpulse,
            kUnboundedImpulse);
  }
  if (p.friction > 0.0) {
    add_row(rows, data, info, kFriction, 0.0, 0.0, -p.friction * dt, p.friction * dt);
  }
  for (int row = 0; row < kRows; ++row) {
    if (!emitted_[row]) internalSetAppliedImpulse(row, 0.0);
  }
}

void JointDriveConstraint::add_row(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                   const btContactSolverInfo& info, Row row, double v_target,
                                   double compliance, double lo, double hi) {
  btMultiBodySolverConstraint& c = rows.expandNonInitializing();
  c.m_orgConstraint = this;
  c.m_orgDofIndex = row;
  c.m_solverBodyIdA = data.m_fixedBodyId;
  c.m_solverBodyIdB = data.m_fixedBodyId;
  c.m_overrideNumSolverIterations = -1;
  const btVector3 zero(0, 0, 0);
  const double qd = fillMultiBodyConstraint(c, data, jacobianA(row), nullptr, zero, zero, zero,
                                            zero, 0.0, info, lo, hi, false, 1.0, false, v_target);
  if (c.m_jacDiagABInv > 0.0) {
    // Soft row: effective inverse mass d plus the compliance (header).
    const double d = 1.0 / c.m_jacDiagABInv;
    const double jdi = 1.0 / (d + compliance);
    c.m_jacDiagABInv = jdi;
    c.m_rhs = (v_target - qd) * jdi;
    c.m_cfm = compliance * jdi;
  }
  emitted_[row] = true;
}

}  // namespace griplab::engine
