// The receiver of a handover (experiments/object_receiver.h), the place phase's lowering
// (trial_protocol.h place_depth_m) and the release bookkeeping (release_watch.h), against their
// closed forms.

#include "experiments/object_receiver.h"

#include "experiments/release_watch.h"
#include "experiments/trial_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace griplab::experiments {
namespace {

constexpr double kTight = 1e-12;

TEST(ObjectReceiver, DirectionFromItsUpComponentAndAzimuth) {
  ObjectReceiver r;
  r.weights = 1.0;
  r.up = -1.0;
  EXPECT_LT((r.direction_W() + Eigen::Vector3d::UnitZ()).norm(), kTight);
  EXPECT_NEAR(r.angle_from_gravity_rad(), 0.0, kTight);
  r.up = 0.5;
  r.azimuth_rad = 0.7;
  const Eigen::Vector3d d = r.direction_W();
  EXPECT_NEAR(d.norm(), 1.0, kTight);
  EXPECT_NEAR(d.z(), 0.5, kTight);
  EXPECT_NEAR(std::atan2(d.y(), d.x()), 0.7, kTight);
  EXPECT_NEAR(r.angle_from_gravity_rad(), 2.0 * std::numbers::pi / 3.0, 1e-12);  // acos(-0.5)
}

TEST(ObjectReceiver, HeldStillThePullIsTheRampExactly) {
  ObjectReceiver r;
  r.weights = 2.0;
  r.up = 0.6;
  r.start_s = 0.5;
  r.ramp_s = 1.0;
  const double weight_N = 0.8;
  ReceiverPull pull(r, weight_N);
  const Eigen::Vector3d p(0.1, 0.2, 0.3), v = Eigen::Vector3d::Zero();
  EXPECT_EQ(pull.force_W(0.4, p, v), Eigen::Vector3d::Zero());
  EXPECT_FALSE(pull.started());
  (void)pull.force_W(0.5, p, v);
  EXPECT_TRUE(pull.started());
  EXPECT_LT((pull.force_W(1.0, p, v) - 0.5 * 2.0 * weight_N * r.direction_W()).norm(), 1e-12);
  EXPECT_LT((pull.force_W(3.0, p, v) - 2.0 * weight_N * r.direction_W()).norm(), 1e-12);
  // Let go of: the spring pulls the object back towards the anchor, the damper against its motion.
  const Eigen::Vector3d moved = p + Eigen::Vector3d(0.0, 0.0, 0.01);
  const Eigen::Vector3d f = pull.force_W(3.0, moved, Eigen::Vector3d(0.0, 0.0, 0.1));
  EXPECT_NEAR(f.z(), 2.0 * weight_N * 0.6 - r.stiffness_N_per_m * 0.01 - r.damping_N_s_per_m * 0.1, 1e-12);
}

TEST(ObjectReceiver, RefusesBadValuesAndAPullAfterTheTrial) {
  ObjectReceiver r;
  r.weights = 1.0;
  r.up = 1.5;
  EXPECT_EQ(r.validate(10.0).size(), 1U);
  r.up = 0.0;
  r.start_s = 12.0;
  ASSERT_EQ(r.validate(10.0).size(), 1U);
  EXPECT_NE(r.validate(10.0)[0].find("protocol.receiver_start_s"), std::string::npos);
  r.weights = 0.0;
  EXPECT_TRUE(r.validate(10.0).empty()) << "no receiver, no timing to check";
}

TEST(PlaceDepth, CosineRampThenConstantSpeed) {
  const double v = 0.05, T = kPlaceRamp_s;
  EXPECT_EQ(place_depth_m(0.0, v), 0.0);
  EXPECT_NEAR(place_depth_m(T, v), 0.5 * v * T, kTight);
  EXPECT_NEAR(place_depth_m(T + 1.0, v), v * (1.0 + 0.5 * T), kTight);
  // Continuous speed: the depth's slope at the ramp's end is v.
  const double h = 1e-6;
  EXPECT_NEAR((place_depth_m(T + h, v) - place_depth_m(T - h, v)) / (2 * h), v, 1e-6);
}

TEST(ReleaseWatch, PromptFalseAndMissingReleases) {
  ReleaseWatch prompt;
  prompt.place_started(5.0);
  prompt.support(5.5, 0.01, 0.05);  // below the threshold: not yet
  prompt.support(5.6, 0.2, 0.05);
  prompt.stage(5.65, true);
  std::vector<double> m = prompt.place_measures(true);
  EXPECT_NEAR(m[0], 0.6, kTight);
  EXPECT_NEAR(m[1], 0.05, 1e-12);
  EXPECT_EQ(m[2], 0.0);
  EXPECT_EQ(m[3], 1.0);

  ReleaseWatch early;  // released in transport, before the place phase
  early.stage(3.0, true);
  early.place_started(5.0);
  early.support(5.1, 1.0, 0.05);
  m = early.place_measures(true);
  EXPECT_EQ(m[2], 1.0);
  EXPECT_LT(m[1], 0.0);

  ReleaseWatch never;
  never.place_started(5.0);
  never.support(5.1, 1.0, 0.05);
  m = never.place_measures(false);
  EXPECT_TRUE(std::isnan(m[1]));
  EXPECT_EQ(m[2], 0.0);

  ReleaseWatch handover;
  handover.pull_started(4.0);
  handover.stage(4.7, true);
  m = handover.handover_measures(120.0, 2.0);
  EXPECT_EQ(m[2], 1.0);
  EXPECT_NEAR(m[3], 0.7, 1e-12);
}

}  // namespace
}  // namespace griplab::experiments
