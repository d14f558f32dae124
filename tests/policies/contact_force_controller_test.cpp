// TacDexGrasp's contact force controller (policies/contact_force_controller.h, Eq. 6) against
// its closed form: tau = sum J_i^T e_i, and q_control = q + kp tau + ki sum(tau dt) +
// kd (tau - tau_prev)/dt, with a bumpless start.

#include "policies/contact_force_controller.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace griplab::policies {
namespace {

FingerForceError finger(int joints, int seed, const Eigen::Vector3d& error_W) {
  FingerForceError f;
  std::srand(static_cast<unsigned>(seed));
  f.J_W = Eigen::Matrix<double, 3, Eigen::Dynamic>::Random(3, joints);
  f.error_W = error_W;
  return f;
}

TEST(ContactForceController, IsThePidOfTheJacobianTransposeTorque) {
  const int n = 5;
  const double dt = 0.002;
  const ContactForceGains gains{0.1, 10.0, 0.001};
  ContactForceController c(n, gains, dt);
  const std::vector<FingerForceError> fingers{finger(n, 1, {0.3, -0.2, 1.0}), finger(n, 2, {-0.5, 0.1, 0.0})};
  const Eigen::VectorXd tau = fingers[0].J_W.transpose() * fingers[0].error_W +
                              fingers[1].J_W.transpose() * fingers[1].error_W;
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -0.5, 0.5);
  const Eigen::VectorXd first = c.update(q, fingers);
  EXPECT_LT((c.tau_Nm() - tau).norm(), 1e-15);
  EXPECT_LT((first - (q + gains.kp * tau + gains.ki * dt * tau)).norm(), 1e-15) << "no derivative yet";
  std::vector<FingerForceError> halved = fingers;
  for (FingerForceError& f : halved) f.error_W *= 0.5;
  const Eigen::VectorXd second = c.update(q, halved);
  const Eigen::VectorXd expected = q + gains.kp * 0.5 * tau + gains.ki * dt * 1.5 * tau +
                                   gains.kd * (0.5 * tau - tau) / dt;
  EXPECT_LT((second - expected).norm(), 1e-13);
}

TEST(ContactForceController, NoFingersAndZeroErrorHoldTheIntegral) {
  const int n = 3;
  ContactForceController c(n, {0.1, 5.0, 0.0}, 0.001);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.2);
  const Eigen::VectorXd q_held(Eigen::Vector3d(0.3, 0.1, 0.25));
  c.start_from(q, q_held);
  EXPECT_LT((c.update(q, {}) - q_held).norm(), 1e-15) << "bumpless: the servo keeps its target";
  const std::vector<FingerForceError> idle{finger(n, 3, Eigen::Vector3d::Zero())};
  EXPECT_LT((c.update(q, idle) - q_held).norm(), 1e-15);
  c.reset();
  EXPECT_LT((c.update(q, {}) - q).norm(), 1e-15);
}

TEST(ContactForceController, RefusesMismatchedSizes) {
  EXPECT_THROW(ContactForceController(0, {}, 0.001), std::invalid_argument);
  EXPECT_THROW(ContactForceController(3, {}, 0.0), std::invalid_argument);
  ContactForceController c(3, {0.1, 0.0, 0.0}, 0.001);
  EXPECT_THROW((void)c.update(Eigen::VectorXd::Zero(2), {}), std::invalid_argument);
  const std::vector<FingerForceError> wrong{finger(4, 1, Eigen::Vector3d::UnitX())};
  EXPECT_THROW((void)c.update(Eigen::VectorXd::Zero(3), wrong), std::invalid_argument);
  EXPECT_THROW(c.start_from(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)), std::invalid_argument)
      << "a bumpless start needs ki > 0";
}

}  // namespace
}  // namespace griplab::policies
