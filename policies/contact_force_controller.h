#pragma once
// The contact force controller of TacDexGrasp (Eq. 6, `../shared/papers/tacdexgrasp.txt`):
// a joint-position PID on the joint torque that the fingertip force errors ask for,
//
//   tau       = sum_i J_i(q)^T (f_target_i - f_current_i)
//   q_control = q + k_p tau + k_i integral(tau) dt + k_d dtau/dt,
//
// sent to the hand's position servos. A servo of stiffness K then adds about K k_p tau of
// torque at once and K k_i integral(tau) over time: the integral holds a force the error no
// longer asks for, so the loop settles with f_current = f_target.
//
// Inputs, per finger in contact: J_i the 3 x n linear Jacobian of its contact point in world
// axes (columns the hand's joints), and both forces as the finger exerts them ON THE OBJECT,
// world frame. Fingers not listed contribute nothing. The derivative is a backward difference
// over the controller's period (zero on the first update).

#include <Eigen/Core>

#include <span>

namespace griplab::policies {

struct ContactForceGains {
  double kp = 0.0;  ///< rad / (N m)
  double ki = 0.0;  ///< rad / (N m s)
  double kd = 0.0;  ///< rad s / (N m)
};

/// One finger's share of the loop: its contact Jacobian and its force error.
struct FingerForceError {
  Eigen::Matrix<double, 3, Eigen::Dynamic> J_W;  ///< d p_contact / d q, world axes [m/rad]
  Eigen::Vector3d error_W = Eigen::Vector3d::Zero();  ///< f_target - f_current, on the object [N]
};

class ContactForceController {
 public:
  ContactForceController(int joints, const ContactForceGains& gains, double period_s);

  void reset();
  /// Bumpless start: resets, then sets the integral so that an update with no error commands
  /// `q_command` at `q` (the servo keeps the torque it had). Needs ki > 0.
  void start_from(const Eigen::VectorXd& q, const Eigen::VectorXd& q_command);
  [[nodiscard]] double period_s() const { return period_s_; }

  /// Joint position commands from the measured joint positions `q` and the fingers' errors.
  [[nodiscard]] Eigen::VectorXd update(const Eigen::VectorXd& q, std::span<const FingerForceError> fingers);

  /// The torque the last update asked for [N m].
  [[nodiscard]] const Eigen::VectorXd& tau_Nm() const { return tau_; }

 private:
  ContactForceGains gains_;
  double period_s_;
  bool started_ = false;
  Eigen::VectorXd tau_;
  Eigen::VectorXd tau_integral_;
  Eigen::VectorXd tau_previous_;
};

}  // namespace griplab::policies
