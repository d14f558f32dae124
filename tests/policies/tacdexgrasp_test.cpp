// TacDexGrasp's transport-stage controller (policies/tacdexgrasp.h): the sensor frames and signs
// into the QP (closed-form two-finger hold), Eq. 4's bound from the measured shear, Eq. 6 on
// the fingers in touch only, reset, and refused parameters and observations.

#include "policies/tacdexgrasp.h"

#include "tests/support/facing_sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace griplab::policies {
namespace {

constexpr double kTight = 1e-12;
constexpr int kJoints = 4;

// Two fingertip sensors facing each other across an object on the x axis (facing_sensors.h).
TactileObservation sensor(double side, double normal_N, double shear_up_N) {
  return test_support::facing_sensor(side, normal_N, shear_up_N);
}

HandObservation pair_observation(double normal_N, double shear_up_N) {
  HandObservation o;
  o.sensors.tactile = {sensor(1.0, normal_N, shear_up_N), sensor(-1.0, normal_N, shear_up_N)};
  o.q = Eigen::VectorXd::Zero(kJoints);
  Eigen::Matrix<double, 3, Eigen::Dynamic> J0 = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, kJoints);
  Eigen::Matrix<double, 3, Eigen::Dynamic> J1 = J0;
  J0(0, 0) = 0.05;   // joint 0 moves sensor 0 along +x, 0.05 m per rad
  J0(2, 1) = 0.03;   // joint 1 moves it up, along its surface
  J1(0, 2) = -0.05;  // joint 2 moves sensor 1 along -x
  o.J_W = {J0, J1};
  return o;
}

TacDexGraspParams fixed_estimates() {
  TacDexGraspParams p;
  p.estimate = 0.0;
  p.tactile_lower_bound = 0.0;
  p.beta_smooth = 0.0;
  p.facets = 4.0;
  p.G_init_N = 2.0;
  p.mu_init = 0.8;
  return p;
}

TEST(TacDexGrasp, TargetsAreTheQpOfTheSensorFrames) {
  const TacDexGraspParams p = fixed_estimates();
  TacDexGrasp policy(p, kJoints, 2);
  policy.update(pair_observation(1.0, 0.0));
  // The closed form of tests/policies/contact_force_qp_test.cpp: each finger carries tau up at
  // normal tau / a, a = mu cos(pi/4), tau = W / (2 + beta2 (1 + 1/a^2)).
  const double a = p.mu_init * std::cos(std::numbers::pi / 4.0);
  const double tau = p.G_init_N / (2.0 + p.beta_penalty * (1.0 + 1.0 / (a * a)));
  const TacDexGraspStep& step = policy.last_step();
  EXPECT_EQ(step.fingers_in_touch, 2);
  EXPECT_LT((step.target_W[0] - Eigen::Vector3d(tau / a, 0.0, tau)).norm(), kTight) << "pushes +x, lifts";
  EXPECT_LT((step.target_W[1] - Eigen::Vector3d(-tau / a, 0.0, tau)).norm(), kTight) << "pushes -x, lifts";
}

TEST(TacDexGrasp, TheContactFrameFollowsTheMeasuredContactNormal) {
  TactileObservation flat = sensor(1.0, 1.0, 0.0);
  Eigen::Matrix3d R = contact_frame_W(flat);
  EXPECT_LT((R.col(0) - Eigen::Vector3d::UnitX()).norm(), kTight) << "n = z_T on a flat face";
  EXPECT_LT((R.col(1) - Eigen::Vector3d::UnitZ()).norm(), kTight) << "d = x_T";
  // Touching with the tip's side: the normal 30 degrees from z_T towards x_T.
  TactileObservation side = flat;
  side.contact_normal_T = Eigen::Vector3d(std::sin(M_PI / 6), 0.0, std::cos(M_PI / 6));
  R = contact_frame_W(side);
  const Eigen::Vector3d n_W = flat.T_W_T.linear() * side.contact_normal_T;
  EXPECT_LT((R.col(0) - n_W).norm(), kTight);
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), kTight);
  EXPECT_NEAR(R.determinant(), 1.0, kTight);
  EXPECT_NEAR(R.col(1).dot(n_W), 0.0, kTight) << "d in the tangent plane";
}

TEST(TacDexGrasp, TheMeasuredShearSetsALowerBoundOnTheNormalTarget) {
  TacDexGraspParams p = fixed_estimates();
  p.tactile_lower_bound = 1.0;
  TacDexGrasp policy(p, kJoints, 2);
  // The object pulls each sensor down by 1.2 N (its weight, sliding): Eq. 4 asks for 1.2 / 0.8.
  policy.update(pair_observation(1.0, -1.2));
  for (const Eigen::Vector3d& f : policy.last_step().target_W) EXPECT_GE(std::abs(f.x()), 1.2 / 0.8 - kTight);
}

// Eq. 4 with Eq. 5's estimate: mu^t is the largest ratio |f_t| / f_n of the same readings
// (or more, from the window), so the floor |f_t,i| / mu^t is at most f_n,i at every finger and
// equals it at the finger with the largest ratio. The bound can hold a normal force up; it can
// never ask for more than the finger already presses.
TEST(TacDexGrasp, WithEstimatedMuEquationFourNeverAsksMoreThanTheMeasuredNormal) {
  TacDexGraspParams p;
  p.mu_window = 1.0;
  TacDexGrasp policy(p, kJoints, 2);
  HandObservation o = pair_observation(1.0, 0.0);
  o.sensors.tactile[0].shear_T.x() = -0.6;
  o.sensors.tactile[1].shear_T.x() = -0.3;
  policy.update(o);
  EXPECT_NEAR(policy.last_step().mu, 0.6, kTight);
  EXPECT_NEAR(policy.last_step().normal_min_N[0], 1.0, kTight) << "the largest ratio: its own normal";
  EXPECT_NEAR(policy.last_step().normal_min_N[1], 0.5, kTight) << "0.3 / 0.6 of its normal";

  p.mu_window = 100.0;
  TacDexGrasp windowed(p, kJoints, 2);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> normal_N(0.1, 3.0), ratio(0.0, 1.4);
  for (int k = 0; k < 1000; ++k) {
    for (TactileObservation& t : o.sensors.tactile) {
      t.normal_N = normal_N(rng);
      t.shear_T.x() = -ratio(rng) * t.normal_N;
    }
    windowed.update(o);
    for (std::size_t s = 0; s < 2; ++s) {
      ASSERT_LE(windowed.last_step().normal_min_N[s], o.sensors.tactile[s].normal_N * (1.0 + kTight)) << k;
    }
  }
}

TEST(TacDexGrasp, CommandsAreEquationSixOnTheNormalForceOfTheFingersInTouch) {
  TacDexGraspParams p = fixed_estimates();
  p.kp = 0.2;
  p.ki = 3.0;
  TacDexGrasp policy(p, kJoints, 2);
  HandObservation o = pair_observation(1.0, 0.0);
  o.sensors.tactile[1].normal_N = 0.0;  // finger 1 out of touch
  const Eigen::VectorXd q_command = policy.update(o);
  const TacDexGraspStep& step = policy.last_step();
  EXPECT_EQ(step.fingers_in_touch, 1);
  EXPECT_EQ(step.target_W[1], Eigen::Vector3d::Zero());
  // The measured force on the object: sensor 0 pushes +x with 1 N. Only the normal error
  // drives the joints; the target's lift (tangential, +z) is the passive friction's.
  ASSERT_GT(std::abs(step.target_W[0].z()), 0.1);
  const Eigen::Vector3d error(step.target_W[0].x() - 1.0, 0.0, 0.0);
  const Eigen::VectorXd tau = o.J_W[0].transpose() * error;
  const Eigen::VectorXd expected = o.q + p.kp * tau + p.ki * p.period_s * tau;
  EXPECT_LT((q_command - expected).norm(), kTight);
  EXPECT_EQ(q_command(1), 0.0) << "no push along the surface";
  EXPECT_EQ(q_command(2), 0.0) << "finger 1's joint is left alone";
}

TEST(TacDexGrasp, ThePostureReferenceReplacesTheMeasuredJointPositions) {
  TacDexGraspParams p = fixed_estimates();
  p.posture_reference = 1.0;
  TacDexGrasp from_start(p, kJoints, 2);
  p.posture_reference = 0.0;
  TacDexGrasp as_printed(p, kJoints, 2);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(kJoints, 0.2);
  from_start.start(q0, q0);
  as_printed.start(q0, q0);
  HandObservation moved = pair_observation(1.0, 0.0);
  moved.q = q0 + Eigen::VectorXd::Constant(kJoints, 0.05);  // the object pushed the fingers
  const Eigen::VectorXd held = from_start.update(moved);
  const Eigen::VectorXd followed = as_printed.update(moved);
  EXPECT_LT((followed - held - Eigen::VectorXd::Constant(kJoints, 0.05)).norm(), kTight)
      << "the same force correction, about the start posture instead of the measured one";
}

TEST(TacDexGrasp, StartIsBumplessAndResetIsBitIdentical) {
  TacDexGraspParams p;
  TacDexGrasp policy(p, kJoints, 2);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(kJoints, 0.1);
  const Eigen::VectorXd held = Eigen::VectorXd::Constant(kJoints, 0.3);
  policy.start(q, held);
  HandObservation untouched = pair_observation(0.0, 0.0);
  untouched.q = q;
  EXPECT_LT((policy.update(untouched) - held).norm(), kTight) << "no error: the servos keep their command";
  std::vector<Eigen::VectorXd> first, second;
  for (int run = 0; run < 2; ++run) {
    policy.start(q, held);
    for (int k = 0; k < 30; ++k) {
      HandObservation o = pair_observation(0.5 + 0.02 * k, -0.1 * k);
      o.q = q;
      (run == 0 ? first : second).push_back(policy.update(o));
    }
  }
  for (size_t k = 0; k < first.size(); ++k) EXPECT_EQ(first[k], second[k]) << "update " << k;
}

TEST(TacDexGrasp, RefusesBadParametersAndObservations) {
  TacDexGraspParams fractional;
  fractional.facets = 8.5;
  EXPECT_THROW(TacDexGrasp(fractional, kJoints, 2), std::invalid_argument);
  TacDexGraspParams half_switch;
  half_switch.tactile_lower_bound = 0.5;
  EXPECT_THROW(TacDexGrasp(half_switch, kJoints, 2), std::invalid_argument);
  TacDexGraspParams no_beta;
  no_beta.beta_smooth = no_beta.beta_penalty = 0.0;
  EXPECT_THROW(TacDexGrasp(no_beta, kJoints, 2), std::invalid_argument);
  TacDexGraspParams low_mu;
  low_mu.mu_init = 0.1;
  EXPECT_THROW(TacDexGrasp(low_mu, kJoints, 2), std::invalid_argument);
  TacDexGrasp policy(TacDexGraspParams{}, kJoints, 2);
  HandObservation wrong = pair_observation(1.0, 0.0);
  wrong.J_W.pop_back();
  EXPECT_THROW(policy.update(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace griplab::policies
