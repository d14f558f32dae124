#pragma once
// Internal to engine/ (exposes Bullet types): the actuator and the passive losses of one
// 1-dof joint of a btMultiBody, as implicit constraint rows solved with the contacts.
//
// Rows (each emitted only when it acts):
//   servo     PD position servo with an effort limit, integrated implicitly:
//               tau = kp (q* - q') + kd (qd* - qd'),   |tau| <= effort,
//             where q' = q + dt qd' and qd' are the joint position and velocity at the END of
//             the step (Bullet integrates positions with the new velocity). Rewritten as a
//             soft velocity constraint: tau = (v_t - qd') / (c dt) with the target velocity
//             v_t = (kp (q* - q) + kd qd*) / (kp dt + kd) and the compliance
//             c = 1 / (dt (kp dt + kd)) [rad/s per N m s]. The row's impulse lambda = tau dt,
//             clamped to [-effort dt, effort dt], is exact; the solver's projected Gauss-Seidel
//             finds it jointly with the contacts and the other joints.
//   damping   viscous joint damping tau = -d qd', the same soft row with kp = 0, kd = d and no
//             limit (implicit, so stable for any d dt / I).
//   friction  Coulomb joint friction: a hard row qd' = 0 whose impulse is limited to
//             +-friction dt (the usual Bullet joint-friction motor).
//
// The applied impulses of the last step are read back per row (getAppliedImpulse(row));
// a row that was not emitted in the last step reads 0.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace griplab::engine {

struct JointDriveParams {
  bool servo_on = false;
  double kp = 0.0;         ///< N m/rad (N/m for a prismatic joint)
  double kd = 0.0;         ///< N m s/rad (N s/m)
  double q_target = 0.0;   ///< rad (m)
  double qd_target = 0.0;  ///< rad/s (m/s)
  double effort = 0.0;     ///< servo effort limit, N m (N)
  double damping = 0.0;    ///< N m s/rad (N s/m)
  double friction = 0.0;   ///< N m (N)
};

class JointDriveConstraint final : public btMultiBodyConstraint {
 public:
  enum Row { kServo = 0, kDamping = 1, kFriction = 2, kRows = 3 };

  JointDriveConstraint(btMultiBody* body, int link);

  JointDriveParams params;

  /// Torque (force) of `row` in the last step: its impulse / dt [N m or N].
  [[nodiscard]] double row_effort(Row row, double dt_s);

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  /// Adds one row on the joint's velocity with impulse bounds [lo, hi]; `compliance` > 0
  /// makes it soft (target `v_target`, impulse (v_target - qd') / compliance).
  void add_row(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
               const btContactSolverInfo& info, Row row, double v_target, double compliance,
               double lo, double hi);

  bool emitted_[kRows] = {false, false, false};
};

}  // namespace griplab::engine
