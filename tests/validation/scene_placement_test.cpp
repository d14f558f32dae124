// Several objects on one table (engine/scene_placement.h): the LEAP Hand at its pre-grasp over
// a YCB plum, four more YCB scans placed around it. At placement every pair of objects is at
// least the margin apart (FCL surface distance) and no other object reaches into the
// keep-out radius; once settled (0.5 s) no object moves more than 1 mm over the next 2 s, and
// no pair comes closer than the margin less that 1 mm. (engine_scene_placement_test checks
// the packing itself, without a hand.)

#include "engine/distance_geometry.h"
#include "experiments/experiment.h"
#include "../experiments/test_files.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;

constexpr double kMargin_m = 0.01;
constexpr double kStill_m = 1e-3;
constexpr double kSettle_s = 0.5;
constexpr double kWatch_s = 2.0;

TEST(ScenePlacement, FiveYcbObjectsSettleApartAndStayPut) {
  if (!fs::exists(fs::path(GRIPLAB_SOURCE_DIR) / "../shared/meshes/ycb")) {
    GTEST_SKIP() << "../shared/meshes/ycb (the YCB scans) is absent";
  }
  const test::TempDir dir;
  const fs::path file = dir.path() / "five.toml";
  std::ofstream(file) << "[experiment]\nname = \"five\"\n[hand]\ncard = \"leap_hand\"\n"
                      << "[object]\ncard = \"ycb_plum\"\n[scene]\n"
                      << "other_objects = \"ycb_apple, ycb_lemon, ycb_orange, ycb_rubiks_cube\"\n"
                      << "placement_margin_m = " << kMargin_m << "\n";
  const Experiment e(load_experiment(file, {}));
  const ResolvedTrial r = e.resolve(0);
  ASSERT_EQ(r.other_objects.size(), 4u);
  engine::HandSceneSpec spec;
  spec.world = r.inputs.scene.world;
  spec.object = r.inputs.scene.object;
  spec.hand = r.hand_model;
  spec.others = r.other_objects;
  spec.placement_margin_m = kMargin_m;
  spec.placement_seed = 7;
  engine::HandScene scene(spec);

  std::vector<engine::DistanceGeometry> geometry{engine::DistanceGeometry(spec.object)};
  for (const engine::ObjectSpec& o : spec.others) geometry.emplace_back(o);
  const auto pose_O = [&](std::size_t i) {
    return i == 0 ? scene.object_shape_pose_W() : scene.other_object_shape_pose_W(static_cast<int>(i - 1));
  };
  const auto closest_pair_m = [&] {
    double closest = INFINITY;
    for (std::size_t i = 0; i < geometry.size(); ++i) {
      for (std::size_t j = i + 1; j < geometry.size(); ++j) {
        closest = std::min(closest, engine::distance_m(geometry[i], pose_O(i), geometry[j], pose_O(j)));
      }
    }
    return closest;
  };
  const auto positions = [&] {
    std::vector<Eigen::Vector3d> p{scene.object_state().T_W_B.translation()};
    for (int i = 0; i < scene.other_object_count(); ++i) p.push_back(scene.other_object_state(i).T_W_B.translation());
    return p;
  };
  const double placed_m = closest_pair_m();
  EXPECT_GE(placed_m, kMargin_m - 1e-9);
  const Eigen::Vector2d axis = scene.object_state().T_W_B.translation().head<2>();
  for (int i = 0; i < scene.other_object_count(); ++i) {
    const Eigen::Vector2d c = scene.other_object_state(i).T_W_B.translation().head<2>();
    EXPECT_GT((c - axis).norm(), spec.keep_out_radius_m) << spec.others[static_cast<std::size_t>(i)].name;
  }

  const Eigen::VectorXd q = scene.to_hand_order(scene.card().pre_grasp_posture_rad);
  const Eigen::Isometry3d T_W_B = scene.initial_hand_pose_W();
  const auto run_for = [&](double t_s) {
    for (long k = 0; k < std::lround(t_s / scene.time_step_s()); ++k) {
      scene.hand().set_joint_targets(q);
      scene.set_hand_target(T_W_B);
      scene.step();
    }
  };
  run_for(kSettle_s);
  const std::vector<Eigen::Vector3d> settled = positions();
  run_for(kWatch_s);
  const std::vector<Eigen::Vector3d> after = positions();
  double moved_m = 0.0;
  for (std::size_t i = 0; i < settled.size(); ++i) moved_m = std::max(moved_m, (after[i] - settled[i]).norm());
  const double closest_m = closest_pair_m();
  std::printf("[placement] closest pair at placement %.2f mm, after %.1f s %.2f mm; largest move over %.1f s after settling %.4f mm\n",
              1e3 * placed_m, kSettle_s + kWatch_s, 1e3 * closest_m, kWatch_s, 1e3 * moved_m);
  EXPECT_LT(moved_m, kStill_m);
  EXPECT_GE(closest_m, kMargin_m - kStill_m);
  EXPECT_TRUE(scene.failure().empty()) << scene.failure();
}

}  // namespace
}  // namespace griplab::experiments
