// The tactile synergy controller on the LEAP Hand in whole trials (experiments/hand_trial.h,
// policies/tactile_synergy.h): placed on the table it lets go within 0.3 s of the support's
// first push and never before, and in a handover it lets go of a pull that lifts more than
// the object's weight, not of one towards the floor or across (the net force on the fingers
// then still points down: the detector's limit, README "Tactile synergy controller and the
// league").

#include "engine/robot/grasp_synergy_ik.h"
#include "experiments/hand_card.h"
#include "experiments/hand_trial.h"
#include "experiments/release_watch.h"

#include "tests/support/leap_hand_model.h"

#include <gtest/gtest.h>

#include <memory>

namespace griplab::experiments {
namespace {

constexpr std::size_t kFirstProtocolMeasure = 3;  // after the two hold checks and the rotation

std::shared_ptr<const engine::HandModel> leap_hand() { return test_support::leap_hand_model(); }

std::shared_ptr<const policies::GraspSynergy> tripod() {
  static const auto synergy = [] {
    const engine::HandModel& h = *leap_hand();
    const engine::SynergyPostures t = engine::solve_grasp_synergy(h.card, h.robot, *h.card.synergy("tripod"));
    std::vector<policies::SynergySample> samples;
    for (std::size_t i = 0; i < t.sizes_m.size(); ++i) samples.push_back({t.sizes_m[i], t.postures[i]});
    return std::make_shared<const policies::GraspSynergy>("tripod", samples, t.fingers);
  }();
  return synergy;
}

HandTrialInputs ball_grasp() {
  HandTrialInputs in;
  in.scene.hand = leap_hand();
  in.scene.object.shape = engine::ShapeKind::sphere;
  in.scene.object.size_m = Eigen::Vector3d::Constant(0.03);  // radius: a 60 mm ball
  in.scene.object.mass_kg = 0.06;
  in.scene.object.mu = 0.8;
  in.policy = "tactile_synergy";
  in.synergy = tripod();
  in.sensors.tactile.rate_Hz = 100.0;
  in.protocol.settle_s = 0.2;
  in.protocol.close_timeout_s = 4.0;
  in.protocol.squeeze_s = 0.5;
  in.protocol.lift_height_m = 0.05;
  in.protocol.lift_s = 1.0;
  in.seed = 11;
  return in;
}

TEST(SynergyRelease, PlacedOnTheTableItLetsGoPromptlyAfterTheSupportPushes) {
  HandTrialInputs in = ball_grasp();
  in.protocol.hold_s = 0.5;
  in.protocol.place_s = 2.0;
  in.protocol.release_s = 2.0;
  in.place_measures = true;
  const engine::TrialMetrics m = run_hand_trial(in);
  ASSERT_TRUE(m.invalid_reason.empty()) << m.invalid_reason;
  EXPECT_FALSE(m.slipped);
  ASSERT_EQ(m.measures.size(), kFirstProtocolMeasure + kPlaceMeasureKeys.size());
  const double* place = &m.measures[kFirstProtocolMeasure];
  EXPECT_NEAR(place[0], 0.05 / 0.05 + 0.5 * kPlaceRamp_s, 0.05) << "support after the lift's height at 50 mm/s";
  EXPECT_GE(place[1], 0.0) << "released before the support pushed";
  EXPECT_LE(place[1], 0.3);
  EXPECT_EQ(place[2], 0.0) << "false release";
  EXPECT_EQ(place[3], 1.0) << "fingers still on the object at the end";
}

/// A handover of a pull of `weights` object weights along world z component `up` (azimuth 0).
std::vector<double> handover(double weights, double up) {
  HandTrialInputs in = ball_grasp();
  in.protocol.hold_s = 2.5;
  in.protocol.receiver.weights = weights;
  in.protocol.receiver.up = up;
  in.handover_measures = true;
  const engine::TrialMetrics m = run_hand_trial(in);
  EXPECT_TRUE(m.invalid_reason.empty()) << m.invalid_reason;
  EXPECT_FALSE(m.slipped) << "lost before the pull";
  return {m.measures.begin() + kFirstProtocolMeasure, m.measures.end()};
}

TEST(SynergyRelease, AHandoverLetsGoOfAnUpwardPullAndKeepsTheOthers) {
  const std::vector<double> upward = handover(2.5, 1.0);
  EXPECT_NEAR(upward[0], 180.0, 1e-9);
  EXPECT_EQ(upward[2], 1.0) << "a pull of 2.5 weights straight up was not released";
  // The net force turns up once the pull passes the weight: 1/2.5 of the 1 s ramp.
  EXPECT_GT(upward[3], 0.4);
  EXPECT_LT(upward[3], 0.4 + 0.3);
  EXPECT_EQ(handover(2.5, -1.0)[2], 0.0) << "a pull towards the floor was released";
  EXPECT_EQ(handover(2.5, 0.0)[2], 0.0) << "a pull across: the net force still points down";
}

}  // namespace
}  // namespace griplab::experiments
