// The tactile synergy controller (policies/tactile_synergy.h): the band law in its three
// regions, the thresholds from the carried load, the states (close, grasp, release) and when
// RELEASE may fire, on two fingertip sensors facing each other across an object (their normal
// forces cancel in the net force F), and its synergy table (grasp_synergy.h).

#include "policies/tactile_synergy.h"

#include "policies/policy_registry.h"
#include "tests/support/facing_sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace griplab::policies {
namespace {

constexpr double kTight = 1e-12;
constexpr int kJoints = 2;

/// The two facing sensors (facing_sensors.h), each pressed with `normal_N` and pulled up along
/// +z by `shear_up_N`.
HandObservation pair(double normal_N, double shear_up_N, bool carrying = true) {
  using test_support::facing_sensor;
  HandObservation o;
  o.sensors.tactile = {facing_sensor(1.0, normal_N, shear_up_N), facing_sensor(-1.0, normal_N, shear_up_N)};
  o.q = Eigen::VectorXd::Zero(kJoints);
  o.carrying = carrying;
  return o;
}

/// Posture = (size, -size): joint 0 reads the size back.
std::shared_ptr<const GraspSynergy> line_synergy() {
  std::vector<SynergySample> samples;
  for (const double g : {0.02, 0.06, 0.10}) samples.push_back({g, Eigen::Vector2d(g, -g)});
  return std::make_shared<GraspSynergy>("pinch", samples, std::vector<int>{0, 1});
}

HandPolicyContext context() { return {kJoints, 2, line_synergy()}; }

/// A policy closed 9 mm onto the object and established: both sensors touching inside the band.
TactileSynergy established(const TactileSynergyParams& p) {
  TactileSynergy policy(p, context());
  policy.start(Eigen::VectorXd::Zero(kJoints), Eigen::VectorXd::Zero(kJoints));
  for (int k = 0; k < 30; ++k) (void)policy.update(pair(0.0, 0.0, false));  // 9 mm closed in free air
  (void)policy.update(pair(p.normal_offset_N + 0.5 * p.band_width_N, 0.0));
  (void)policy.update(pair(p.normal_offset_N + 0.5 * p.band_width_N, 0.0));
  return policy;
}

TEST(GraspSynergy, InterpolatesAndClampsToItsRange) {
  const auto s = line_synergy();
  EXPECT_NEAR(s->posture(0.04)[0], 0.04, kTight);
  EXPECT_NEAR(s->posture(0.085)[1], -0.085, kTight);
  EXPECT_NEAR(s->posture(0.5)[0], 0.10, kTight);
  EXPECT_NEAR(s->posture(0.0)[0], 0.02, kTight);
  EXPECT_THROW(GraspSynergy("x", {{0.02, Eigen::Vector2d::Zero()}}, {0}), std::invalid_argument);
  EXPECT_THROW(GraspSynergy("x", {{0.02, Eigen::Vector2d::Zero()}, {0.02, Eigen::Vector2d::Zero()}}, {0}),
               std::invalid_argument);
}

TEST(TactileSynergy, BandLawClosesBelowHoldsInsideOpensAbove) {
  const double K = 2e-4, low = 1.0, high = 1.5;
  EXPECT_NEAR(band_size_step_m(0.4, low, high, K), -K * 0.6, kTight);  // below: close
  EXPECT_EQ(band_size_step_m(1.0, low, high, K), 0.0);                 // inside: hold
  EXPECT_EQ(band_size_step_m(1.2, low, high, K), 0.0);
  EXPECT_EQ(band_size_step_m(1.5, low, high, K), 0.0);
  EXPECT_NEAR(band_size_step_m(2.1, low, high, K), K * 0.6, kTight);   // above: open
}

TEST(TactileSynergy, ThresholdsFollowTheTangentialForce) {
  TactileSynergyParams p;
  TactileSynergy policy = established(p);
  // Each sensor carries 0.4 N of weight (force on it downwards): f_t = 0.4 N.
  const double size_before = policy.grasp_size_m();
  const Eigen::VectorXd& q = policy.update(pair(0.5, -0.4));
  const GraspEstimate e = policy.estimate();
  EXPECT_NEAR(e.tangential_N, 0.4, kTight);
  EXPECT_NEAR(e.normal_low_N, p.G * 0.4 + p.normal_offset_N, kTight);
  EXPECT_NEAR(e.normal_high_N, e.normal_low_N + p.band_width_N, kTight);
  EXPECT_NEAR(policy.grasp_size_m(), size_before - p.K_m_per_N * (e.normal_low_N - 0.5), kTight);
  EXPECT_NEAR(q[0], policy.grasp_size_m(), kTight);  // the command is the synergy's posture
  EXPECT_EQ(policy.stage(), HandPolicyStage::grasping);
}

TEST(TactileSynergy, OnTheTableTheThresholdIsTheOffsetAlone) {
  TactileSynergyParams p;
  TactileSynergy policy = established(p);
  (void)policy.update(pair(0.5, -0.4, false));
  EXPECT_NEAR(policy.estimate().normal_low_N, p.normal_offset_N, kTight);
  (void)policy.update(pair(0.5, -0.4, true));
  EXPECT_NEAR(policy.estimate().normal_low_N, p.G * 0.4 + p.normal_offset_N, kTight);
  // A load pushing the fingers up (a support taking the object) needs no grip.
  (void)policy.update(pair(0.5, 0.4, true));
  EXPECT_NEAR(policy.estimate().normal_low_N, p.normal_offset_N, kTight);
}

TEST(TactileSynergy, ClosesAtItsSpeedUntilContactThenRegulates) {
  TactileSynergyParams p;
  TactileSynergy policy(p, context());
  policy.start(Eigen::VectorXd::Zero(kJoints), Eigen::VectorXd::Zero(kJoints));
  EXPECT_EQ(policy.stage(), HandPolicyStage::closing);
  for (int k = 1; k <= 10; ++k) {
    (void)policy.update(pair(0.0, 0.0, false));
    EXPECT_NEAR(policy.grasp_size_m(), 0.10 - k * p.close_speed_m_s * p.period_s, 1e-12);
  }
  // One sensor touches: the band law takes over (still closing: the grasp is not made yet).
  HandObservation one = pair(0.0, 0.0, false);
  one.sensors.tactile[0].normal_N = 0.2;
  (void)policy.update(one);
  const double g = policy.grasp_size_m();
  (void)policy.update(one);
  EXPECT_NEAR(policy.grasp_size_m(), g - p.K_m_per_N * (p.normal_offset_N - 0.1), kTight);
  EXPECT_EQ(policy.stage(), HandPolicyStage::closing);
  (void)policy.update(pair(p.normal_offset_N, 0.0, false));
  EXPECT_EQ(policy.stage(), HandPolicyStage::grasping);
}

TEST(TactileSynergy, ReleasesOnlyWhenAHeldLoadTurnsAgainstGravity) {
  TactileSynergyParams p;
  TactileSynergy policy = established(p);
  // On the table, before the lift: neither a load along gravity arms it nor a push upwards
  // releases it.
  for (int k = 0; k < 5; ++k) (void)policy.update(pair(1.0, -0.3, false));
  for (int k = 0; k < 5; ++k) (void)policy.update(pair(1.0, 0.3, false));
  EXPECT_FALSE(policy.armed());
  EXPECT_EQ(policy.stage(), HandPolicyStage::grasping);
  // Lifting, while the table still pushes: no release either.
  for (int k = 0; k < 5; ++k) (void)policy.update(pair(1.0, 0.3));
  EXPECT_FALSE(policy.armed());
  EXPECT_EQ(policy.stage(), HandPolicyStage::grasping);
  // Lifted: the weight pulls the sensors down; armed once it lasts confirm_s (3 updates).
  (void)policy.update(pair(1.5, -0.3));
  (void)policy.update(pair(1.5, -0.3));
  EXPECT_FALSE(policy.armed());
  (void)policy.update(pair(1.5, -0.3));
  EXPECT_TRUE(policy.armed());
  // Horizontal net force (a side jolt: one finger presses 0.4 N more): 90 deg from gravity,
  // inside the margin: no release.
  HandObservation side = pair(1.5, 0.0);
  side.sensors.tactile[0].normal_N = 1.7;
  side.sensors.tactile[1].normal_N = 1.3;
  for (int k = 0; k < 5; ++k) (void)policy.update(side);
  EXPECT_EQ(policy.stage(), HandPolicyStage::grasping);
  // Too small to count, though upwards.
  for (int k = 0; k < 5; ++k) (void)policy.update(pair(1.5, 0.04));
  EXPECT_EQ(policy.stage(), HandPolicyStage::grasping);
  // The support takes the weight and more: a blip of two updates is not enough...
  (void)policy.update(pair(1.5, 0.2));
  (void)policy.update(pair(1.5, 0.2));
  (void)policy.update(pair(1.5, -0.3));
  EXPECT_EQ(policy.stage(), HandPolicyStage::grasping);
  // ...three are: release.
  for (int k = 0; k < 3; ++k) (void)policy.update(pair(1.5, 0.2));
  EXPECT_EQ(policy.stage(), HandPolicyStage::releasing);
}

TEST(TactileSynergy, ReleaseOpensByKTimesTheForceUntilNoneRemains) {
  TactileSynergyParams p;
  TactileSynergy policy = established(p);
  for (int k = 0; k < 3; ++k) (void)policy.update(pair(1.0, -0.3));
  for (int k = 0; k < 3; ++k) (void)policy.update(pair(1.0, 0.3));
  ASSERT_EQ(policy.stage(), HandPolicyStage::releasing);
  double g = policy.grasp_size_m();
  (void)policy.update(pair(0.8, 0.0));
  EXPECT_NEAR(policy.grasp_size_m(), g + p.K_m_per_N * 0.8, kTight);
  g = policy.grasp_size_m();
  (void)policy.update(pair(0.0, 0.0));
  EXPECT_EQ(policy.grasp_size_m(), g);
  EXPECT_EQ(policy.stage(), HandPolicyStage::releasing);
}

TEST(TactileSynergy, ResetRestoresTheStartBitForBit) {
  TactileSynergyParams p;
  TactileSynergy policy = established(p);
  (void)policy.update(pair(1.0, -0.3));
  policy.reset();
  TactileSynergy fresh(p, context());
  EXPECT_EQ(policy.grasp_size_m(), fresh.grasp_size_m());
  EXPECT_EQ(policy.stage(), fresh.stage());
  EXPECT_EQ(policy.armed(), fresh.armed());
}

TEST(TactileSynergy, RefusesAMissingSynergyAndBadParameters) {
  EXPECT_THROW(TactileSynergy(TactileSynergyParams{}, HandPolicyContext{kJoints, 2, nullptr}), std::invalid_argument);
  EXPECT_THROW(TactileSynergy(TactileSynergyParams{}, HandPolicyContext{3, 2, line_synergy()}), std::invalid_argument);
  EXPECT_THROW(TactileSynergy(TactileSynergyParams{}, HandPolicyContext{kJoints, 1, line_synergy()}),
               std::invalid_argument);
  TactileSynergyParams bad;
  bad.K_m_per_N = -1.0;
  EXPECT_THROW(TactileSynergy(bad, context()), std::invalid_argument);
  EXPECT_NO_THROW((void)make_hand_policy("tactile_synergy", {{"G", 2.0}}, context()));
  EXPECT_THROW(check_hand_policy_params("tactile_synergy", {{"G_gain", 2.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace griplab::policies
