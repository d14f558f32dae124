// Cost per simulated step of a pinch trial, split into Bullet's own stepping and what
// griplab adds around it (sensors, policy, force loop, outcome metrics). Reported as
// counters: us/step in Bullet, us/step in total, and griplab's share of the total.
//
//   build/tests/bench/pinch_step_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "experiments/experiment.h"
#include "policies/policy_registry.h"

#include <benchmark/benchmark.h>

namespace {

using namespace griplab::experiments;

void BM_PinchTrialStep(benchmark::State& state, const char* experiment,
                       std::vector<std::string> sets) {
  sets.push_back("experiment.trials_per_group=1");
  const Experiment e(load_experiment(
      std::filesystem::path(GRIPLAB_SOURCE_DIR) / "experiments" / (std::string(experiment) + ".toml"),
      sets));
  const ResolvedTrial r = e.resolve(0);
  double bullet_s = 0.0;
  double loop_s = 0.0;
  long steps = 0;
  for (auto _ : state) {
    auto policy = griplab::policies::make_policy(r.policy_name, r.policy_params);
    auto controller = griplab::policies::make_force_controller(r.controller_name, r.controller_params);
    TrialTiming timing;
    benchmark::DoNotOptimize(run_pinch_trial(r.inputs, *policy, *controller, {}, &timing));
    bullet_s += timing.bullet_s;
    loop_s += timing.loop_s;
    steps += timing.steps;
  }
  state.counters["bullet_us_per_step"] = 1e6 * bullet_s / static_cast<double>(steps);
  state.counters["total_us_per_step"] = 1e6 * loop_s / static_cast<double>(steps);
  state.counters["griplab_share_pct"] = 100.0 * (loop_s - bullet_s) / loop_s;
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}

// A rigid cube held open loop (critical_mu at 1.10 x the Coulomb grip).
BENCHMARK_CAPTURE(BM_PinchTrialStep, critical_mu_cube, "critical_mu",
                  {"grip.coulomb_factor=1.1", "object.mu=0.5", "object.mass_kg=0.2"})
    ->Unit(benchmark::kMillisecond);
// The muffin mesh with the load-grip filter, shear-compliant pads and sensor noise.
BENCHMARK_CAPTURE(BM_PinchTrialStep, kl_sweep_muffin, "kl_sweep",
                  {"object.card=muffin", "policy.K_L=1.3"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
