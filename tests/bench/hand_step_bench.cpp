// Cost of one 1 kHz step of the LEAP hand (assets/hands/leap_hand/, 16 joints, implicit servos,
// URDF damping and friction rows, the arm's six rows) in a MultibodyWorld: in free air, and
// palm down with the three finger pads pressed onto a box on the table. Counters: contact
// points on the hand (per step) and us/step inside Bullet's stepSimulation.
//
//   build/tests/hand_step_bench --benchmark_min_time=2

#include "engine/robot/articulated_hand.h"
#include "engine/robot/multibody_world.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <vector>

namespace {

using namespace griplab::engine;

std::filesystem::path leap_urdf() {
  return std::filesystem::path(GRIPLAB_SOURCE_DIR) / "assets/hands/leap_hand/leap_hand.urdf";
}

/// Lowest world z of a link's collision geometry (its hulls' points and boxes' corners).
double lowest_z(const ArticulatedHand& hand, const RobotDescription& robot, int link) {
  double z = std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d T_W_L = hand.link_pose_W(link);
  for (const CollisionElement& e : robot.links[static_cast<std::size_t>(link)].collisions) {
    std::vector<Eigen::Vector3d> points_C = e.hull_points_C;
    for (int i = 0; i < 8 && e.kind == CollisionKind::box; ++i) {
      points_C.push_back(0.5 * Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1)
                                   .cwiseProduct(e.box_size_m));
    }
    for (const Eigen::Vector3d& p : points_C) z = std::min(z, (T_W_L * e.T_L_C * p).z());
  }
  return z;
}

struct LeapScene {
  RobotDescription robot = load_robot_description(leap_urdf());
  MultibodyWorld world{WorldSettings{}};
  ArticulatedHand hand{world, robot, settings()};

  static HandSettings settings() {
    HandSettings s;  // palm down: the pads of the straight fingers face -z
    s.T_W_B.translation() = Eigen::Vector3d(0, 0, 0.3);
    return s;
  }

  /// A box on the table whose top is 2 mm below the finger pads; the MCP joints then flex
  /// by 0.1 rad, which presses the pads onto it.
  void add_box_under_fingers() {
    double pad_z = std::numeric_limits<double>::infinity();
    for (const char* tip : {"fingertip", "fingertip_2", "fingertip_3"}) {
      pad_z = std::min(pad_z, lowest_z(hand, robot, hand.link_index(tip)));
    }
    RigidBoxSpec box;
    const double top_z = pad_z - 0.002;
    box.size_m = Eigen::Vector3d(0.08, 0.12, top_z);
    box.mass_kg = 0.5;
    box.T_W_B.translation() = Eigen::Vector3d(0.11, -0.03, 0.5 * top_z);
    world.add_box(box);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(hand.num_joints());
    for (const char* mcp : {"1", "5", "9"}) q[hand.joint_index(mcp)] = 0.1;
    hand.set_joint_targets(q);
  }

  int hand_contacts() const {
    std::vector<BodyContact> contacts;
    int n = 0;
    for (int l = 0; l < hand.num_links(); ++l) {
      hand.link_contacts(l, contacts);
      n += static_cast<int>(contacts.size());
    }
    return n;
  }
};

void BM_LeapHandStep(benchmark::State& state, bool touching_box) {
  if (!std::filesystem::exists(leap_urdf())) {
    state.SkipWithError("assets/hands/leap_hand/leap_hand.urdf is missing");
    return;
  }
  LeapScene scene;
  scene.hand.set_flange_target(scene.hand.wrist_pose_W());
  if (touching_box) scene.add_box_under_fingers();
  for (int k = 0; k < 500; ++k) scene.world.step();  // settle onto the box
  const double bullet_before_s = scene.world.bullet_wall_s();
  long steps = 0;
  for (auto _ : state) {
    scene.world.step();
    ++steps;
  }
  state.counters["hand_contacts"] = scene.hand_contacts();
  state.counters["bullet_us_per_step"] =
      1e6 * (scene.world.bullet_wall_s() - bullet_before_s) / static_cast<double>(steps);
}

BENCHMARK_CAPTURE(BM_LeapHandStep, free_air, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LeapHandStep, fingertips_on_box, true)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
