// The grasp synergies realized by the LEAP Hand's servos (issue "tactile synergy", the synergy
// test): in free space, palm down under gravity as in a top grasp, the hand commanded to a
// synergy's posture for grasp size g settles with its thumb and index pads g apart within 1 mm,
// over the whole range the table covers.

#include "engine/robot/articulated_hand.h"
#include "engine/robot/grasp_synergy_ik.h"
#include "engine/robot/multibody_world.h"
#include "experiments/hand_card.h"
#include "policies/grasp_synergy.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace griplab::engine {
namespace {

constexpr double kRealizedTolerance_m = 1e-3;
constexpr double kSettle_s = 1.0;


TEST(GraspSynergyFreeSpaceTest, ServosRealizeTheCommandedSizeWithinOneMillimetre) {
  const experiments::LoadedHand h =
      experiments::load_hand_card(std::filesystem::path(GRIPLAB_SOURCE_DIR) / "assets/hands/leap_hand.toml");
  for (const SynergySpec& spec : h.card.synergies) {
    SCOPED_TRACE(spec.name);
    const SynergyPostures table = solve_grasp_synergy(h.card, h.robot, spec);
    std::vector<policies::SynergySample> samples;
    for (std::size_t i = 0; i < table.sizes_m.size(); ++i) samples.push_back({table.sizes_m[i], table.postures[i]});
    const policies::GraspSynergy synergy(spec.name, samples, table.fingers);

    MultibodyWorld world{WorldSettings{}};
    HandSettings settings;
    settings.T_W_B.translation() = Eigen::Vector3d(0, 0, 0.5);
    settings.T_B_S = h.card.T_B_S;
    settings.gains = {h.card.servo_kp_Nm_per_rad, h.card.servo_kd_Nm_s_per_rad};
    settings.q0 = synergy.posture(synergy.max_size_m());
    ArticulatedHand hand(world, h.robot, settings);
    hand.set_flange_target(hand.wrist_pose_W());
    const int steps = static_cast<int>(kSettle_s / world.settings().time_step_s);
    double worst_m = 0.0;
    // From the largest size down, and between sample points (interpolated postures).
    for (double g = synergy.max_size_m(); g >= synergy.min_size_m(); g -= 0.0075) {
      hand.set_joint_targets(synergy.posture(g));
      for (int k = 0; k < steps; ++k) world.step();
      const double realized_m = thumb_index_distance_m(hand, h.card);
      EXPECT_NEAR(realized_m, g, kRealizedTolerance_m) << "commanded " << g;
      worst_m = std::max(worst_m, std::abs(realized_m - g));
    }
    std::cout << spec.name << ": " << synergy.min_size_m() * 1e3 << "-" << synergy.max_size_m() * 1e3
              << " mm, worst realized error " << worst_m * 1e3 << " mm\n";
  }
}

}  // namespace
}  // namespace griplab::engine
