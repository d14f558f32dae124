// The LEAP Hand's grasp synergies (engine/robot/grasp_synergy_ik.h): each held posture puts
// the thumb and index pads at its size apart, by a forward-kinematics check on a fresh hand,
// and the table is one continuous path from the pre-grasp. That the servos hold the commands
// there is tests/validation/grasp_synergy_free_space_test.cpp's to show.

#include "engine/robot/grasp_synergy_ik.h"

#include "engine/robot/articulated_hand.h"
#include "engine/robot/multibody_world.h"
#include "experiments/hand_card.h"
#include "policies/grasp_synergy.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace griplab::engine {
namespace {

experiments::LoadedHand leap() {
  return experiments::load_hand_card(std::filesystem::path(GRIPLAB_SOURCE_DIR) / "assets/hands/leap_hand.toml");
}


TEST(GraspSynergyIkTest, EveryPostureHasItsSizeAndTheTableSpansTheObjects) {
  const experiments::LoadedHand h = leap();
  ASSERT_EQ(h.card.synergies.size(), 3U);
  MultibodyWorld world{WorldSettings{}};
  HandSettings settings;
  settings.servos_on = false;
  ArticulatedHand hand(world, h.robot, settings);
  for (const SynergySpec& spec : h.card.synergies) {
    SCOPED_TRACE(spec.name);
    const SynergyPostures s = solve_grasp_synergy(h.card, h.robot, spec);
    ASSERT_GE(s.sizes_m.size(), 2U);
    // The benchmark's objects are 40-100 mm across: the table must cover them.
    EXPECT_LT(s.sizes_m.front(), 0.035);
    EXPECT_GT(s.sizes_m.back(), 0.100);
    for (std::size_t i = 0; i < s.sizes_m.size(); ++i) {
      hand.reset_joint_positions(s.held[i]);
      EXPECT_NEAR(thumb_index_distance_m(hand, h.card), s.sizes_m[i], 2 * kSynergyTolerance_m) << "size " << s.sizes_m[i];
      // The servos' sag under gravity is small: commands and held postures differ little.
      EXPECT_LT((s.held[i] - s.postures[i]).cwiseAbs().maxCoeff(), 0.05) << "size " << s.sizes_m[i];
      if (i > 0) {
        EXPECT_NEAR(s.sizes_m[i] - s.sizes_m[i - 1], kSynergyStep_m, 1e-9);
        // Continuous: 1 mm of size moves no joint by more than 0.05 rad.
        EXPECT_LT((s.postures[i] - s.postures[i - 1]).cwiseAbs().maxCoeff(), 0.05) << "size " << s.sizes_m[i];
      }
    }
    EXPECT_EQ(s.fingers.size(), 2U + spec.follow_index.size());
    // The policy layer takes the table as it is.
    std::vector<policies::SynergySample> samples;
    for (std::size_t i = 0; i < s.sizes_m.size(); ++i) samples.push_back({s.sizes_m[i], s.postures[i]});
    const policies::GraspSynergy synergy(spec.name, samples, s.fingers);
    EXPECT_EQ(synergy.joint_count(), hand.num_joints());
  }
}

TEST(GraspSynergyIkTest, FollowersCopyTheIndexFinger) {
  const experiments::LoadedHand h = leap();
  const SynergySpec* power = h.card.synergy("power");
  ASSERT_NE(power, nullptr);
  const SynergyPostures s = solve_grasp_synergy(h.card, h.robot, *power);
  MultibodyWorld world{WorldSettings{}};
  ArticulatedHand hand(world, h.robot, HandSettings{});
  const FingerSpec& index = h.card.fingers[static_cast<std::size_t>(h.card.finger_index("index"))];
  for (const std::string& name : power->follow_index) {
    const FingerSpec& f = h.card.fingers[static_cast<std::size_t>(h.card.finger_index(name))];
    for (std::size_t k = 0; k < f.joints.size(); ++k) {
      const Eigen::VectorXd& q = s.postures.front();
      EXPECT_DOUBLE_EQ(q[hand.joint_index(f.joints[k])], q[hand.joint_index(index.joints[k])]) << name;
    }
  }
}

}  // namespace
}  // namespace griplab::engine
