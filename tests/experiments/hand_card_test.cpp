// Hand cards (experiments/hand_card.h): the parallel jaw's card is the pinch gripper's
// defaults, key for key; the LEAP Hand's card loads with its robot and checks against it.

#include "engine/input_error.h"
#include "experiments/experiment.h"
#include "experiments/hand_card.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <fstream>

namespace griplab::experiments {
namespace {

using test::write_experiment_file;

TEST(HandCard, PinchGripperCardIsTheDefaultHand) {
  const test::TempDir dir;
  const Experiment plain(load_experiment(write_experiment_file(dir, "[experiment]\nname = \"a\"\n"), {}));
  const Experiment carded(
      load_experiment(write_experiment_file(dir, "[experiment]\nname = \"b\"\n[hand]\ncard = \"pinch_gripper\"\n"), {}));
  const engine::HandSpec a = plain.resolve(0).inputs.scene.hand;
  const engine::HandSpec b = carded.resolve(0).inputs.scene.hand;
  EXPECT_EQ(a.palm_mass_kg, b.palm_mass_kg);
  EXPECT_EQ(a.max_opening_m, b.max_opening_m);
  EXPECT_EQ(a.pad_width_m, b.pad_width_m);
  EXPECT_EQ(a.taxels_y, b.taxels_y);
  EXPECT_EQ(a.pad_modulus_Pa, b.pad_modulus_Pa);
  EXPECT_EQ(a.pad_shear_damping_N_s_per_m, b.pad_shear_damping_N_s_per_m);
  EXPECT_EQ(a.closing_speed_m_s, b.closing_speed_m_s);
  EXPECT_EQ(a.finger_motor_force_N, b.finger_motor_force_N);
  EXPECT_EQ(a.max_grip_N, b.max_grip_N);
  EXPECT_EQ(plain.resolve(0).hand_model, nullptr);
}

TEST(HandCard, LeapHandLoadsWithItsRobot) {
  const LoadedHand h = load_hand_card(hand_card_path("leap_hand"));
  EXPECT_EQ(h.card.name, "leap_hand");
  EXPECT_EQ(h.robot.joints.size(), 16u);
  ASSERT_EQ(h.card.fingers.size(), 4u);
  EXPECT_EQ(h.card.fingers[3].name, "thumb");
  EXPECT_EQ(h.card.posture_joints.size(), 16u);
  EXPECT_TRUE(h.card.validate(h.robot).empty());
  EXPECT_EQ(hand_card_kind(hand_card_path("pinch_gripper")), "parallel_jaw");
}

TEST(HandCard, AnArticulatedCardGivesTheTrialItsHand) {
  const test::TempDir dir;
  const Experiment e(
      load_experiment(write_experiment_file(dir, "[experiment]\nname = \"c\"\n[hand]\ncard = \"leap_hand\"\n"), {}));
  const ResolvedTrial r = e.resolve(0);
  ASSERT_NE(r.hand_model, nullptr);
  EXPECT_EQ(r.hand_model->card.name, "leap_hand");
}

TEST(HandCard, AnArticulatedHandRefusesGripPolicyKeys) {
  const test::TempDir dir;
  const auto file = write_experiment_file(dir, "[experiment]\nname = \"d\"\n[hand]\ncard = \"leap_hand\"\n");
  for (const char* set : {"policy.K_L=2", "grip.initial_N=1", "force_controller.Kp_per_s=3"}) {
    try {
      const Experiment e(load_experiment(file, {set}));
      ADD_FAILURE() << set << " was accepted";
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find("precomputed_squeeze"), std::string::npos) << err.what();
    }
  }
}

TEST(HandCard, AnArticulatedHandTakesItsHandPolicysKeysOnly) {
  const test::TempDir dir;
  const auto file = write_experiment_file(dir, "[experiment]\nname = \"e\"\n[hand]\ncard = \"leap_hand\"\n");
  const Experiment tdg(load_experiment(file, {"policy.name=tacdexgrasp", "policy.kp=0.2"}));
  const ResolvedTrial r = tdg.resolve(0);
  EXPECT_EQ(r.policy_name, "tacdexgrasp");
  EXPECT_EQ(r.policy_params.at("kp"), 0.2);
  for (const char* set : {"policy.K_L=2", "force_controller.Kp_per_s=3", "policy.facets=2"}) {
    EXPECT_THROW(Experiment(load_experiment(file, {"policy.name=tacdexgrasp", set})), InputError) << set;
  }
  // A comparison names each policy's keys under it; the squeeze's groups skip TacDexGrasp's.
  const Experiment squeeze(load_experiment(file, {"policy.tacdexgrasp.kp=0.2"}));
  EXPECT_EQ(squeeze.resolve(0).policy_name, "precomputed_squeeze");
}

}  // namespace
}  // namespace griplab::experiments
