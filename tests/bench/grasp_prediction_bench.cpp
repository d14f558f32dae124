// Cost of the prediction stage per trial for the LEAP Hand (engine/grasp/hand_pregrasp.h) and
// the pinch gripper (pinch_pregrasp.h: its scene, the frame, normals, the jaw's candidates), and
// of its parts: building the trial's scene (which every trial does anyway), and the prediction
// from that scene (mirror, one noisy Azure Kinect frame, segmentation, object estimate, FCL
// hulls of the hand and the object, candidates checked best first). Objects: the YCB apple
// (the first candidate is clear), the tuna fish can (a dozen are checked first) and the mug
// (every candidate checked, no grasp).
//
//   build/tests/grasp_prediction_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "engine/grasp/hand_pregrasp.h"
#include "engine/grasp/pinch_pregrasp.h"
#include "engine/prepared_mesh.h"
#include "experiments/hand_card.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace griplab::engine;

HandSceneSpec leap_over(const char* scan) {
  static const std::shared_ptr<const HandModel> hand = [] {
    griplab::experiments::LoadedHand loaded =
        griplab::experiments::load_hand_card(GRIPLAB_SOURCE_DIR "/assets/hands/leap_hand.toml");
    auto m = std::make_shared<HandModel>();
    m->card = std::move(loaded.card);
    m->robot = std::move(loaded.robot);
    return m;
  }();
  HandSceneSpec spec;
  spec.hand = hand;
  spec.object.shape = ShapeKind::mesh;
  spec.object.mesh_file = std::filesystem::path(GRIPLAB_SOURCE_DIR) / "../shared/meshes/ycb" / scan;
  spec.object.mesh_collision = MeshCollision::convex_hull;
  spec.object_yaw_rad = 0.4;
  spec.object.prepared_mesh = prepare_mesh(spec.object);  // once per run, as an experiment does
  return spec;
}

const char* const kScans[] = {"013_apple.obj", "007_tuna_fish_can.obj", "025_mug.obj"};

void BM_HandSceneBuild(benchmark::State& state) {
  const HandSceneSpec spec = leap_over(kScans[state.range(0)]);
  for (auto _ : state) {
    const HandScene scene(spec);
    benchmark::DoNotOptimize(scene.time_s());
  }
  state.SetLabel(kScans[state.range(0)]);
}
BENCHMARK(BM_HandSceneBuild)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_PredictHandPregrasp(benchmark::State& state) {
  const HandSceneSpec spec = leap_over(kScans[state.range(0)]);
  int checked = 0;
  for (auto _ : state) {
    const HandPregrasp p = predict_hand_pregrasp(spec, GraspPredictionSettings{}, false, 5);
    checked = p.checked;
    benchmark::DoNotOptimize(p.T_W_B);
  }
  state.counters["checked"] = checked;
  state.SetLabel(kScans[state.range(0)]);
}
BENCHMARK(BM_PredictHandPregrasp)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_PredictPinchPregrasp(benchmark::State& state) {
  SceneSpec spec;
  spec.object = leap_over(kScans[state.range(0)]).object;
  spec.object_yaw_rad = 0.4;
  int checked = 0;
  for (auto _ : state) {
    const PinchPregraspResult p = predict_pinch_pregrasp(spec, GraspPredictionSettings{}, false, 5);
    checked = p.checked;
    benchmark::DoNotOptimize(p.pregrasp);
  }
  state.counters["checked"] = checked;
  state.SetLabel(kScans[state.range(0)]);
}
BENCHMARK(BM_PredictPinchPregrasp)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
