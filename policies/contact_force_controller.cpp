#include "policies/contact_force_controller.h"

#include <stdexcept>

namespace griplab::policies {

ContactForceController::ContactForceController(int joints, const ContactForceGains& gains,
                                               double period_s)
    : gains_(gains), period_s_(period_s), tau_(Eigen::VectorXd::Zero(joints)),
      tau_integral_(tau_), tau_previous_(tau_) {
  if (joints < 1 || !(period_s > 0.0)) {
    throw std::invalid_argument("ContactForceController: needs joints >= 1 and a period > 0");
  }
}

void ContactForceController::reset() {
  started_ = false;
  tau_.setZero();
  tau_integral_.setZero();
  tau_previous_.setZero();
}

void ContactForceController::start_from(const Eigen::VectorXd& q, const Eigen::VectorXd& q_command) {
  if (!(gains_.ki > 0.0) || q.size() != tau_.size() || q_command.size() != tau_.size()) {
    throw std::invalid_argument("ContactForceController::start_from: needs ki > 0 and n-vectors");
  }
  reset();
  tau_integral_ = (q_command - q) / gains_.ki;
}

Eigen::VectorXd ContactForceController::update(const Eigen::VectorXd& q,
                                               std::span<const FingerForceError> fingers) {
  if (q.size() != tau_.size()) throw std::invalid_argument("ContactForceController: q has the wrong size");
  tau_.setZero();
  for (const FingerForceError& f : fingers) {
    if (f.J_W.cols() != tau_.size()) {
      throw std::invalid_argument("ContactForceController: a Jacobian has the wrong number of columns");
    }
    tau_.noalias() += f.J_W.transpose() * f.error_W;
  }
  tau_integral_ += period_s_ * tau_;
  const Eigen::VectorXd tau_rate = started_ ? Eigen::VectorXd((tau_ - tau_previous_) / period_s_)
                                            : Eigen::VectorXd::Zero(tau_.size());
  tau_previous_ = tau_;
  started_ = true;
  return q + gains_.kp * tau_ + gains_.ki * tau_integral_ + gains_.kd * tau_rate;
}

}  // namespace griplab::policies
