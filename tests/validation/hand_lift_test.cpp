// The LEAP Hand's lift under the pre-computed squeeze (experiments/hand_trial.h) against the
// Coulomb bound on its own measured forces: an object is carried exactly when the friction
// the fingertips can give, mu times the sum of their normal forces, exceeds its weight.

#include "engine/input_error.h"
#include "experiments/hand_card.h"
#include "experiments/hand_trial.h"
#include "experiments/trace_writer.h"

#include "tests/support/leap_hand_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>

namespace griplab::experiments {
namespace {

std::shared_ptr<const engine::HandModel> leap_hand() { return test_support::leap_hand_model(); }

HandTrialInputs cube_lift(double mass_kg, double mu) {
  HandTrialInputs in;
  in.scene.hand = leap_hand();
  in.scene.object.shape = engine::ShapeKind::box;
  in.scene.object.size_m = Eigen::Vector3d::Constant(0.05);
  in.scene.object.mass_kg = mass_kg;
  in.scene.object.mu = mu;
  in.protocol.settle_s = 0.2;
  in.protocol.lift_height_m = 0.05;
  in.protocol.lift_s = 1.0;
  in.protocol.hold_s = 1.0;
  in.seed = 7;
  return in;
}

/// Upper bound on the friction the fingertips gave at the end: mu times the summed normals.
double friction_bound_N(const engine::TrialMetrics& m, const HandTrialInputs& in) {
  const auto fingers = static_cast<double>(in.scene.hand->card.fingers.size());
  return in.scene.object.mu * m.final_grip_N * fingers;
}

TEST(HandLift, ALightCubeIsCarriedAndTheBoundCoversItsWeight) {
  const HandTrialInputs in = cube_lift(0.02, 0.8);
  const engine::TrialMetrics m = run_hand_trial(in);
  ASSERT_TRUE(m.invalid_reason.empty()) << m.invalid_reason;
  EXPECT_FALSE(m.slipped);
  EXPECT_NEAR(m.lift_mm, 50.0, 2.0);
  EXPECT_LT(m.slip_mm, 5.0);
  EXPECT_GT(friction_bound_N(m, in), 0.02 * 9.81);
}

TEST(HandLift, AHeavyCubeBeyondTheBoundFalls) {
  // The squeeze does not depend on the mass: its normal forces are the light cube's, and
  // mu = 0.3 times their sum is far below 0.2 kg x g.
  const HandTrialInputs light = cube_lift(0.02, 0.3);
  const engine::TrialMetrics held = run_hand_trial(light);
  ASSERT_TRUE(held.invalid_reason.empty()) << held.invalid_reason;
  ASSERT_LT(friction_bound_N(held, light), 0.5 * 0.2 * 9.81);
  const engine::TrialMetrics m = run_hand_trial(cube_lift(0.2, 0.3));
  ASSERT_TRUE(m.invalid_reason.empty()) << m.invalid_reason;
  EXPECT_TRUE(m.slipped);
  EXPECT_LT(m.lift_mm, 10.0);
}

TEST(HandLift, AnObjectOutOfReachIsInvalidWithTheReason) {
  HandTrialInputs in = cube_lift(0.05, 0.8);
  in.scene.object.size_m = Eigen::Vector3d(0.01, 0.01, 0.01);  // between the closing fingers
  in.scene.grasp_height_m = 0.2;                               // the hand closes in the air
  const engine::TrialMetrics m = run_hand_trial(in);
  EXPECT_NE(m.invalid_reason.find("did not reach the object"), std::string::npos) << m.invalid_reason;
}

TEST(HandLift, TraceHasEveryFingerAndJointAndEndsWithTheTrial) {
  const auto dir = std::filesystem::path(GRIPLAB_BINARY_DIR) / "test_tmp" / "hand_trace";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "e.toml") << "[experiment]\nname = \"t\"\n[hand]\ncard = \"leap_hand\"\n"
                                   "[protocol]\nsettle_s = 0.1\nlift_s = 0.5\nhold_s = 0.2\n"
                                   "trace_rate_Hz = 100\n";
  const Experiment e(load_experiment(dir / "e.toml", {}));
  const TrialRow row = write_trace_csv(e, 0, dir / "trace.csv");
  std::ifstream in(dir / "trace.csv");
  std::string header;
  std::getline(in, header);
  for (const char* column : {"thumb_normal_N", "index_shear_y_N", "q15_rad", "tau0_Nm", "slip_mm"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  std::string line;
  std::string last;
  int rows = 0;
  while (std::getline(in, line)) {
    last = line;
    ++rows;
  }
  EXPECT_GT(rows, 10);
  EXPECT_EQ(std::stod(last.substr(0, last.find(','))), row.metrics.sim_s);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace griplab::experiments

namespace griplab::experiments {
namespace {

// scene.palm_pose given as the automatic pre-grasp's own pose (relative to the resting centre
// of mass, rpy of its rotation) puts the palm exactly there; another pose moves it.
TEST(HandLift, PalmPoseOverridePlacesThePalm) {
  HandTrialInputs in = cube_lift(0.05, 0.8);
  const engine::HandScene automatic(in.scene);
  const Eigen::Isometry3d T = automatic.initial_hand_pose_W();
  const Eigen::Vector3d d = T.translation() - automatic.object_state().T_W_B.translation();
  const Eigen::Vector3d ypr = T.linear().eulerAngles(2, 1, 0);  // R = Rz(yaw) Ry(pitch) Rx(roll)
  in.scene.palm_pose = {d.x(), d.y(), d.z(), ypr[2], ypr[1], ypr[0]};
  const engine::HandScene given(in.scene);
  EXPECT_TRUE(given.initial_hand_pose_W().isApprox(T, 1e-12));
  in.scene.palm_pose[2] += 0.02;
  const engine::HandScene higher(in.scene);
  EXPECT_NEAR(higher.initial_hand_pose_W().translation().z() - T.translation().z(), 0.02, 1e-12);
  in.scene.palm_pose = {0.0, 0.0, 2.0, 0.0, 0.0, 0.0};
  EXPECT_THROW(engine::HandScene{in.scene}, InputError);
}

}  // namespace
}  // namespace griplab::experiments

namespace griplab::experiments {
namespace {

// grasp.source = prediction: the trial starts from the predicted palm pose and lifts the cube
// (5 cm, 50 g, mu 0.8: well inside the Coulomb bound); an object wider than the hand's opening
// ends the trial as no_grasp with the reason, before anything is simulated.
TEST(HandLift, APredictedPregraspIsWhereTheTrialStartsAndNoPregraspIsNoGrasp) {
  HandTrialInputs in = cube_lift(0.05, 0.8);
  in.grasp_source = engine::GraspSource::prediction;
  const engine::HandPregrasp predicted =
      engine::predict_hand_pregrasp(in.scene, in.prediction, false, camera_noise_seed(in.seed));
  ASSERT_TRUE(predicted.T_W_B) << predicted.no_grasp_reason;
  Eigen::Vector3d first_hand_p_W = Eigen::Vector3d::Constant(NAN);
  const engine::TrialMetrics m = run_hand_trial(in, [&](const HandTraceSample& s) {
    if (std::isnan(first_hand_p_W.x())) first_hand_p_W = s.hand_p_W;
  });
  EXPECT_LT((first_hand_p_W - predicted.T_W_B->translation()).norm(), 1e-3) << "the arm holds the predicted pose";
  EXPECT_EQ(engine::classify(m), engine::Outcome::held) << m.invalid_reason;
  EXPECT_GT(m.lift_mm, 40.0);

  in.scene.object.size_m = Eigen::Vector3d(0.2, 0.2, 0.05);
  const engine::TrialMetrics wide = run_hand_trial(in);
  EXPECT_EQ(engine::classify(wide), engine::Outcome::no_grasp);
  EXPECT_NE(wide.invalid_reason.find("wider than the hand's pre-grasp opening"), std::string::npos) << wide.invalid_reason;
  EXPECT_EQ(wide.sim_s, 0.0);
}

}  // namespace
}  // namespace griplab::experiments
