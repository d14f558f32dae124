// The LEAP hand's robot description (assets/hands/leap_hand/) as an articulated hand: its
// structure and mass against the URDF text, and its servos holding the open posture.

#include "engine/robot/articulated_hand.h"

#include "engine/robot/multibody_world.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace griplab::engine {
namespace {

namespace fs = std::filesystem;

constexpr double kMassTolerance = 0.01;  // relative, against the URDF's <mass> sum
constexpr double kFingertipTolerance_m = 1e-3;
constexpr int kJoints = 16;

fs::path leap_urdf() {
  return fs::path(GRIPLAB_SOURCE_DIR) / "assets/hands/leap_hand/leap_hand.urdf";
}

/// Sum of every <mass value="..."/> in the file, read as text.
double urdf_mass_sum_kg(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::regex mass(R"re(<mass\s+value\s*=\s*"([^"]+)")re");
  double sum = 0.0;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), mass); it != std::sregex_iterator();
       ++it) {
    sum += std::stod((*it)[1].str());
  }
  return sum;
}

TEST(LeapHandTest, HasSixteenRevoluteJointsAndTheUrdfMass) {
  const RobotDescription robot = load_robot_description(leap_urdf());
  int revolute = 0;
  for (const JointDescription& j : robot.joints) revolute += j.kind == JointKind::revolute ? 1 : 0;
  EXPECT_EQ(revolute, kJoints);
  MultibodyWorld world{WorldSettings{}};
  ArticulatedHand hand(world, robot, HandSettings{});
  EXPECT_EQ(hand.num_joints(), kJoints);
  const double expected_kg = urdf_mass_sum_kg(leap_urdf());
  EXPECT_GT(expected_kg, 0.5);
  EXPECT_NEAR(hand.mass_kg() / expected_kg, 1.0, kMassTolerance);
}

// Palm down (fingers horizontal: the largest gravity torques), servos holding the open
// posture q* = 0 for 10 s at 1 kHz. The servos are springs of stiffness kp, so the fingers
// settle where kp (q* - q) balances gravity: q = q* + tau_g / kp, tau_g = sum_k J_k^T m_k g over
// the links' centres of mass (1.4 mm of fingertip sag). Started there, every fingertip stays
// within 1 mm of that static pose.
TEST(LeapHandTest, OpenHandHoldsItsPostureUnderGravity) {
  const RobotDescription robot = load_robot_description(leap_urdf());
  MultibodyWorld world{WorldSettings{}};
  HandSettings settings;
  settings.T_W_B.translation() = Eigen::Vector3d(0, 0, 0.4);
  ArticulatedHand hand(world, robot, settings);
  hand.set_flange_target(hand.wrist_pose_W());
  const int tips[] = {hand.link_index("fingertip"), hand.link_index("fingertip_2"),
                      hand.link_index("fingertip_3"), hand.link_index("thumb_fingertip")};
  for (const int t : tips) ASSERT_GE(t, 0);

  Eigen::VectorXd tau_g = Eigen::VectorXd::Zero(kJoints);
  const Eigen::Vector3d g_W(0, 0, world.settings().gravity_z_m_s2);
  for (int l = 0; l < hand.num_links(); ++l) {
    const LinkDescription& link = robot.links[static_cast<std::size_t>(l)];
    tau_g +=
        hand.jacobian_W(l, link.T_L_I.translation()).topRows<3>().transpose() * link.mass_kg * g_W;
  }
  const ServoGains gains;
  hand.reset_joint_positions(tau_g / gains.kp);
  std::vector<Eigen::Vector3d> expected_W;
  for (const int t : tips) expected_W.push_back(hand.link_pose_W(t).translation());
  hand.set_joint_targets(Eigen::VectorXd::Zero(kJoints));  // start there, servos at q* = 0

  double worst_m = 0.0;
  for (int k = 0; k < 10000; ++k) {
    world.step();
    for (std::size_t i = 0; i < 4; ++i) {
      worst_m = std::max(worst_m, (hand.link_pose_W(tips[i]).translation() - expected_W[i]).norm());
    }
  }
  EXPECT_LT(worst_m, kFingertipTolerance_m);
  RecordProperty("worst_fingertip_error_mm", std::to_string(worst_m * 1e3));
}

}  // namespace
}  // namespace griplab::engine
