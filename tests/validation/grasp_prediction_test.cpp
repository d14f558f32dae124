// The prediction stage on the LEAP Hand (engine/grasp/hand_pregrasp.h) and the pinch gripper
// (engine/grasp/pinch_pregrasp.h). On the LEAP Hand: for every shared YCB
// scan at a random yaw and camera azimuth, the predicted pre-grasp keeps the margin from the
// table and from the object's true shape (the convex hull of its whole collision surface, which
// holds the object, so a clearance from it is never more than the true one); an object the
// camera cannot see gives no grasp with its reason; the prediction is deterministic. The oracle
// (the object's whole surface) keeps the margin as well.

#include "engine/camera/world_mirror.h"
#include "engine/grasp/hand_pregrasp.h"
#include "engine/grasp/pinch_pregrasp.h"
#include "engine/random.h"
#include "experiments/experiment.h"
#include "experiments/experiment_file.h"
#include "experiments/hand_card.h"
#include "policies/policy_registry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

namespace griplab::engine {
namespace {

const std::filesystem::path kYcbDir = "/work/shared/meshes/ycb";

std::shared_ptr<const HandModel> leap_hand() {
  static const std::shared_ptr<const HandModel> hand = [] {
    experiments::LoadedHand loaded = experiments::load_hand_card(GRIPLAB_SOURCE_DIR "/assets/hands/leap_hand.toml");
    auto m = std::make_shared<HandModel>();
    m->card = std::move(loaded.card);
    m->robot = std::move(loaded.robot);
    return m;
  }();
  return hand;
}

std::vector<std::filesystem::path> ycb_scans() {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(kYcbDir)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(kYcbDir)) {
    if (entry.path().extension() == ".obj") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

HandSceneSpec leap_over_scan(const std::filesystem::path& file, double yaw_rad) {
  HandSceneSpec spec;
  spec.hand = leap_hand();
  spec.object.name = file.stem().string();
  spec.object.shape = ShapeKind::mesh;
  spec.object.mesh_file = file;
  spec.object.mass_kg = 0.1;
  spec.object_yaw_rad = yaw_rad;
  return spec;
}

/// The clearance of the hand at palm pose T_W_B from the table and the object's true hull.
double true_clearance_m(const HandSceneSpec& spec, const Eigen::Isometry3d& T_W_B) {
  HandSceneSpec placed = spec;
  placed.palm_T_W_B = T_W_B;
  const HandScene scene(placed);
  std::vector<std::vector<Eigen::Vector3d>> links;
  const Eigen::Isometry3d T_B_W = scene.hand_pose_W().inverse();
  for (int link = 0; link < scene.hand().num_links(); ++link) {
    const BodyId body = scene.hand().link_body(link);
    if (!body.valid()) continue;
    std::vector<Eigen::Vector3d> p = hull_points(collision_surface(scene.world(), body));
    for (Eigen::Vector3d& q : p) q = T_B_W * collision_pose_W(scene.world(), body) * q;
    links.push_back(std::move(p));
  }
  std::vector<Eigen::Vector3d> object = hull_points(collision_surface(scene.world(), scene.object_body()));
  for (Eigen::Vector3d& q : object) q = collision_pose_W(scene.world(), scene.object_body()) * q;
  return PregraspClearance(links, 0.0, object).clearance_m(scene.hand_pose_W());
}

TEST(GraspPrediction, EveryYcbScansPredictedPregraspKeepsTheMarginFromItsTrueShape) {
  const std::vector<std::filesystem::path> scans = ycb_scans();
  if (scans.empty()) GTEST_SKIP() << kYcbDir << " (the YCB meshes) is absent";
  Rng rng(2024);
  int chosen = 0;
  for (const auto& file : scans) {
    const HandSceneSpec spec = leap_over_scan(file, rng.uniform(-std::numbers::pi, std::numbers::pi));
    GraspPredictionSettings settings;
    settings.camera.azimuth_rad = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const HandPregrasp p = predict_hand_pregrasp(spec, settings, false, 7);
    if (!p.T_W_B) {
      std::printf("%-22s no grasp: %s\n", file.stem().c_str(), p.no_grasp_reason.c_str());
      continue;
    }
    ++chosen;
    const double d = true_clearance_m(spec, *p.T_W_B);
    const Eigen::Vector3d com_W = HandScene(spec).object_state().T_W_B.translation();
    const double centre_error_mm = 1e3 * (p.object.com_estimate_W - com_W).head<2>().norm();
    std::printf("%-22s %5zu points, %3d/%3d checked, width %5.1f mm, tilt %+.2f, lift %+.3f, true clearance %5.1f mm, "
                "centre %4.1f mm off\n",
                file.stem().c_str(), p.visible_points, p.checked, p.candidates, 1e3 * p.chosen.width_m,
                p.chosen.tilt_rad, p.chosen.lift_m, 1e3 * d, centre_error_mm);
    EXPECT_GT(d, settings.search.margin_m) << file.stem();
  }
  std::printf("%d of %zu scans have a pre-grasp\n", chosen, scans.size());
}

TEST(GraspPrediction, TheOraclesPregraspKeepsTheMarginToo) {
  const std::vector<std::filesystem::path> scans = ycb_scans();
  if (scans.empty()) GTEST_SKIP() << kYcbDir << " (the YCB meshes) is absent";
  for (const char* name : {"013_apple", "055_baseball", "061_foam_brick", "007_tuna_fish_can"}) {
    const HandSceneSpec spec = leap_over_scan(kYcbDir / (std::string(name) + ".obj"), 0.3);
    const HandPregrasp p = predict_hand_pregrasp(spec, GraspPredictionSettings{}, true, 0);
    ASSERT_TRUE(p.T_W_B) << name << ": " << p.no_grasp_reason;
    EXPECT_GT(true_clearance_m(spec, *p.T_W_B), 0.005) << name;
  }
}

TEST(GraspPrediction, IsTheSameForTheSameSeed) {
  HandSceneSpec spec = leap_over_scan(kYcbDir / "014_lemon.obj", 0.7);
  if (!std::filesystem::exists(spec.object.mesh_file)) GTEST_SKIP() << "no YCB meshes";
  const HandPregrasp a = predict_hand_pregrasp(spec, GraspPredictionSettings{}, false, 11);
  const HandPregrasp b = predict_hand_pregrasp(spec, GraspPredictionSettings{}, false, 11);
  ASSERT_TRUE(a.T_W_B && b.T_W_B);
  EXPECT_EQ(a.T_W_B->matrix(), b.T_W_B->matrix());
  EXPECT_EQ(a.visible_points, b.visible_points);
}

TEST(GraspPrediction, AnObjectTheCameraCannotSeeHasNoGrasp) {
  HandSceneSpec spec;
  spec.hand = leap_hand();
  spec.object.shape = ShapeKind::sphere;
  spec.object.size_m = Eigen::Vector3d::Constant(0.03);
  ObjectSpec wall;
  wall.name = "wall";
  wall.size_m = Eigen::Vector3d(0.3, 0.3, 0.3);
  wall.mass_kg = 2.0;
  spec.others = {wall};
  const HandScene probe(spec);
  const Eigen::Vector3d wall_W = probe.other_object_state(0).T_W_B.translation();

  GraspPredictionSettings settings;
  settings.camera.azimuth_rad = std::atan2(wall_W.y(), wall_W.x());  // behind the wall, looking low
  settings.camera.elevation_rad = 0.15;
  const HandPregrasp hidden = predict_hand_pregrasp(spec, settings, false, 3);
  EXPECT_FALSE(hidden.T_W_B);
  EXPECT_NE(hidden.no_grasp_reason.find("the camera saw 0 points"), std::string::npos) << hidden.no_grasp_reason;

  settings.camera.azimuth_rad += std::numbers::pi;  // from the other side it is in view
  const HandPregrasp seen = predict_hand_pregrasp(spec, settings, false, 3);
  EXPECT_TRUE(seen.T_W_B) << seen.no_grasp_reason;
}

}  // namespace
}  // namespace griplab::engine

namespace griplab::engine {
namespace {

// The parallel jaw (engine/grasp/pinch_pregrasp.h): on every YCB scan the predicted pads keep
// the margin from the table and the object's true hull; the oracle's too.
TEST(PinchGraspPrediction, EveryYcbScansPredictedPadsKeepTheMarginFromItsTrueShape) {
  const std::vector<std::filesystem::path> scans = ycb_scans();
  if (scans.empty()) GTEST_SKIP() << kYcbDir << " (the YCB meshes) is absent";
  Rng rng(77);
  int chosen = 0;
  for (const auto& file : scans) {
    SceneSpec spec;
    spec.object.name = file.stem().string();
    spec.object.shape = ShapeKind::mesh;
    spec.object.mesh_file = file;
    spec.object.mass_kg = 0.1;
    spec.object_yaw_rad = rng.uniform(-std::numbers::pi, std::numbers::pi);
    GraspPredictionSettings settings;
    settings.camera.azimuth_rad = rng.uniform(-std::numbers::pi, std::numbers::pi);
    for (const bool oracle : {false, true}) {
      const PinchPregraspResult p = predict_pinch_pregrasp(spec, settings, oracle, 5);
      if (!p.pregrasp) {
        std::printf("%-22s %-10s no grasp: %s\n", file.stem().c_str(), oracle ? "oracle" : "prediction",
                    p.no_grasp_reason.c_str());
        continue;
      }
      chosen += oracle ? 0 : 1;
      SceneSpec placed = spec;
      placed.pregrasp = p.pregrasp;
      const PinchScene scene(placed);
      std::vector<Eigen::Vector3d> hull = hull_points(scene.object_surface_B());
      for (Eigen::Vector3d& q : hull) q = scene.object_state().T_W_B * q;
      const JawGeometry jaw = JawGeometry::of(spec.hand, spec.hand_clearance_m);
      const double d = PregraspClearance(jaw.pads_H(p.pregrasp->opening_m), 0.0, hull).clearance_m(p.pregrasp->T_W_H);
      std::printf("%-22s %-10s %5zu points, %3d/%3d checked, width %5.1f mm, antipodal %.2f, lift %+.3f, "
                  "true clearance %5.1f mm\n",
                  file.stem().c_str(), oracle ? "oracle" : "prediction", p.visible_points, p.checked, p.candidates,
                  1e3 * p.chosen.width_m, p.chosen.antipodal, p.chosen.lift_m, 1e3 * d);
      EXPECT_GT(d, GraspSearchSettings{}.margin_m) << file.stem() << (oracle ? " (oracle)" : "");
    }
  }
  std::printf("%d of %zu scans have a predicted pinch pre-grasp\n", chosen, scans.size());
}

}  // namespace
}  // namespace griplab::engine

namespace griplab::experiments {
namespace {

// grasp.source = prediction on the pinch gripper: the foam brick (52 x 78 x 51 mm) is grasped
// with its pads square on two opposite faces and lifted at 3 x the Coulomb grip; a 0.3 m box
// is no_grasp before any step.
TEST(PinchGraspPrediction, APredictedPinchLiftsTheBrickAndATooWideBoxHasNoGrasp) {
  const std::filesystem::path file = std::filesystem::path(GRIPLAB_SOURCE_DIR) / "experiments/grasp_prediction_pinch.toml";
  if (!std::filesystem::exists(engine::kYcbDir)) GTEST_SKIP() << "no YCB meshes";
  const Experiment e(load_experiment(file, {"experiment.trials_per_group=1", "object.card=ycb_foam_brick",
                                            "grasp.source=prediction"}));
  const ResolvedTrial r = e.resolve(0);
  const engine::PinchPregraspResult p =
      engine::predict_pinch_pregrasp(r.inputs.scene, r.inputs.prediction, false, camera_noise_seed(r.inputs.seed));
  ASSERT_TRUE(p.pregrasp) << p.no_grasp_reason;
  EXPECT_GT(p.chosen.antipodal, 0.9) << "the pads meet two opposite faces squarely";
  const TrialRow row = e.run(0);
  EXPECT_EQ(row.outcome, engine::Outcome::held) << row.metrics.invalid_reason;
  EXPECT_GT(row.metrics.lift_mm, 40.0);

  TrialInputs wide = r.inputs;
  wide.scene.object = engine::ObjectSpec{};
  wide.scene.object.size_m = Eigen::Vector3d(0.3, 0.3, 0.05);
  const auto policy = policies::make_policy("open_loop", {});
  const auto controller = policies::make_force_controller("ideal", {});
  const engine::TrialMetrics none = run_pinch_trial(wide, *policy, *controller);
  EXPECT_EQ(engine::classify(none), engine::Outcome::no_grasp) << none.invalid_reason;
  EXPECT_NE(none.invalid_reason.find("fits the jaw's opening"), std::string::npos) << none.invalid_reason;
  EXPECT_EQ(none.sim_s, 0.0);
}

}  // namespace
}  // namespace griplab::experiments
