#include "engine/robot/arm_flange_constraint.h"

#include "engine/robot/bullet_convert.h"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace griplab::engine {
namespace {

constexpr int kRows = 6;
// The arm's impulse bound [N s]: far above any load a hand sees.
constexpr double kArmImpulseLimit = 1e9;

}  // namespace

ArmFlangeConstraint::ArmFlangeConstraint(btMultiBody* body)
    : btMultiBodyConstraint(body, nullptr, -1, -1, kRows, /*isUnilateral=*/false,
                            MULTIBODY_CONSTRAINT_FIXED) {
  m_data.resize(kRows);  // the applied impulses; the rows' Jacobians are built per step
  m_maxAppliedImpulse = kArmImpulseLimit;
}

int ArmFlangeConstraint::getIslandIdA() const {
  const btMultiBodyLinkCollider* c = m_bodyA->getBaseCollider();
  return c != nullptr ? c->getIslandTag() : -1;
}

Eigen::Vector3d ArmFlangeConstraint::force_W(double dt_s) {
  return Eigen::Vector3d(getAppliedImpulse(0), getAppliedImpulse(1), getAppliedImpulse(2)) / dt_s;
}

Eigen::Vector3d ArmFlangeConstraint::torque_Bc_W(double dt_s) {
  return Eigen::Vector3d(getAppliedImpulse(3), getAppliedImpulse(4), getAppliedImpulse(5)) / dt_s;
}

void ArmFlangeConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                               btMultiBodyJacobianData& data,
                                               const btContactSolverInfo& info) {
  const double dt = info.m_timeStep;
  const Eigen::Isometry3d T_W_Bc = bt::to_eigen(m_bodyA->getBaseWorldTransform());
  const Eigen::Vector3d dp_W = T_W_Bc_target.translation() - T_W_Bc.translation();
  const Eigen::AngleAxisd rot(T_W_Bc_target.linear() * T_W_Bc.linear().transpose());
  const Eigen::Vector3d r_W = rot.angle() * rot.axis();
  const btVector3 p = bt::to_bt(Eigen::Vector3d(T_W_Bc.translation()));
  for (int i = 0; i < kRows; ++i) {
    btMultiBodySolverConstraint& c = rows.expandNonInitializing();
    c.m_orgConstraint = this;
    c.m_orgDofIndex = i;
    c.m_solverBodyIdA = data.m_fixedBodyId;
    c.m_solverBodyIdB = data.m_fixedBodyId;
    c.m_overrideNumSolverIterations = -1;
    btVector3 axis(0, 0, 0);
    axis[i % 3] = 1.0;
    const btVector3 zero(0, 0, 0);
    const bool angular = i >= 3;
    const double v_target = (angular ? r_W[i % 3] : dp_W[i % 3]) / dt;
    fillMultiBodyConstraint(c, data, nullptr, nullptr, angular ? axis : zero, angular ? zero : axis,
                            p, p, 0.0, info, -m_maxAppliedImpulse, m_maxAppliedImpulse, angular,
                            1.0, false, v_target);
  }
}

}  // namespace griplab::engine
