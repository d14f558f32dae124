// One whole LEAP Hand lift trial (experiments/hand_trial.h: close, pre-computed squeeze, lift
// 50 mm, hold) of a 50 mm cube grasped by three fingertips: us per 1 kHz step in total and
// inside Bullet's stepSimulation, and griplab's share (sensors, protocol, metrics).
//
//   build/tests/hand_trial_bench --benchmark_min_time=1

#include "experiments/hand_card.h"
#include "experiments/hand_trial.h"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace griplab;

void BM_LeapLiftTrial(benchmark::State& state) {
  experiments::LoadedHand loaded =
      experiments::load_hand_card(GRIPLAB_SOURCE_DIR "/assets/hands/leap_hand.toml");
  auto model = std::make_shared<engine::HandModel>();
  model->card = std::move(loaded.card);
  model->robot = std::move(loaded.robot);
  experiments::HandTrialInputs in;
  in.scene.hand = model;
  in.scene.object.size_m = Eigen::Vector3d::Constant(0.05);
  in.scene.object.mass_kg = 0.05;
  in.scene.object.mu = 0.8;
  in.protocol.lift_height_m = 0.05;
  in.protocol.lift_s = 1.0;
  in.protocol.hold_s = 1.0;
  long steps = 0;
  double bullet_s = 0.0;
  double loop_s = 0.0;
  for (auto _ : state) {
    experiments::TrialTiming timing;
    benchmark::DoNotOptimize(experiments::run_hand_trial(in, {}, &timing));
    steps += timing.steps;
    bullet_s += timing.bullet_s;
    loop_s += timing.loop_s;
  }
  state.counters["total_us_per_step"] = 1e6 * loop_s / static_cast<double>(steps);
  state.counters["bullet_us_per_step"] = 1e6 * bullet_s / static_cast<double>(steps);
  state.counters["griplab_share_pct"] = 100.0 * (loop_s - bullet_s) / loop_s;
}
BENCHMARK(BM_LeapLiftTrial)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
