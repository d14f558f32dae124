#pragma once
// Internal to engine/ (exposes Bullet types): the arm holding a floating-base multibody.
//
// The arm is ideal (infinitely stiff and strong) and driven by pose commands: at every step
// the base's centre of mass Bc and its axes must reach the commanded pose T_W_Bc* at the END
// of the step. Six bilateral rows on the base's twist, along the world axes:
//   linear   v_Bc' . e_i = (p*_i - p_i) / dt
//   angular  w_B'  . e_i = r_i / dt,   r = log(R* R^T)  (rotation vector, world frame)
// so the base moves exactly onto the target in one step (full position correction, no
// Baumgarte factor), whatever the fingers do. The rows' impulses are the wrench the arm
// exerts on the hand, at Bc, in world axes: f = lambda_lin / dt, tau_Bc = lambda_ang / dt.
// That is the wrist force/torque reading, before it is moved to the sensor frame.
//
// Why this and not btMultiBodyFixedConstraint: that one corrects position errors with the
// world's global ERP (shared with every other multibody row, 0.2 by default, so the hand
// lags a moving arm by dt/ERP of its motion) and measures rotation errors as XYZ Euler
// angles; this keeps the same rows but closes the error in one step.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include <Eigen/Geometry>

namespace griplab::engine {

class ArmFlangeConstraint final : public btMultiBodyConstraint {
 public:
  explicit ArmFlangeConstraint(btMultiBody* body);

  /// Pose of the base's centre-of-mass frame (Bullet's base frame) to reach at the end of
  /// the next step.
  Eigen::Isometry3d T_W_Bc_target = Eigen::Isometry3d::Identity();

  /// Wrench of the arm on the base in the last step, at Bc, world axes [N, N m].
  [[nodiscard]] Eigen::Vector3d force_W(double dt_s);
  [[nodiscard]] Eigen::Vector3d torque_Bc_W(double dt_s);

  void finalizeMultiDof() override {}
  int getIslandIdA() const override;
  int getIslandIdB() const override { return getIslandIdA(); }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}
};

}  // namespace griplab::engine
