// Sweep throughput against worker threads: trials/s of a rigid sweep (the real critical_mu
// experiment, 4 trials per group = 120 trials, shortened) through Experiment + run_sweep,
// reports included (long enough that the serial report writing and the last trial running
// alone weigh little, as in a real sweep; with 30 trials they cost about 10 %), with
// --jobs 1 and 2, and the speed-up of 2 over 1 printed at the end (medians when run with
// --benchmark_repetitions=N, N > 1; the machine may be shared, so use repetitions, and
// interleave them so that a busy spell does not hit one side only).
//
//   sweep_scaling_bench --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true

#include "experiments/experiment.h"
#include "experiments/experiment_file.h"
#include "experiments/sweep_runner.h"

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using griplab::experiments::Experiment;

/// critical_mu with a 0.5 s hold instead of 5 s (3.4 s simulated, about 0.4 s a trial) and
/// 4 trials per group.
Experiment short_critical_mu() {
  return Experiment(griplab::experiments::load_experiment(
      griplab::experiments::find_experiment("critical_mu"),
      {"protocol.hold_s=0.5", "experiment.trials_per_group=4"}));
}

/// One whole sweep per iteration into a fresh run directory (created and removed untimed).
void BM_SweepScaling(benchmark::State& state) {
  const Experiment experiment = short_critical_mu();
  const fs::path dir = fs::temp_directory_path() /
                       ("griplab_sweep_bench_" + std::to_string(getpid()));
  griplab::experiments::RunOptions options;
  options.out_dir = dir / "run";
  options.jobs = static_cast<unsigned>(state.range(0));
  options.quiet = true;
  options.experiment_text = experiment.file().text;
  std::uint64_t trials = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(dir);
    state.ResumeTiming();
    trials += griplab::experiments::run_sweep(experiment, options).finished;
  }
  fs::remove_all(dir);
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(trials), benchmark::Counter::kIsRate);
  state.counters["jobs"] = static_cast<double>(options.jobs);
}
BENCHMARK(BM_SweepScaling)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

/// The console reporter, remembering trials/s by jobs: each run's, replaced by the median of
/// the repetitions when there are several.
class ScalingReporter final : public benchmark::ConsoleReporter {
 public:
  /// Colours only on a terminal, as the default console reporter does.
  ScalingReporter() : ConsoleReporter(isatty(STDOUT_FILENO) == 1 ? OO_Defaults : OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type != Run::RT_Iteration && !median) continue;
      const auto jobs = run.counters.find("jobs");
      const auto rate = run.counters.find("trials_per_s");
      if (jobs != run.counters.end() && rate != run.counters.end()) {
        rates_[static_cast<int>(jobs->second.value)] = rate->second.value;
      }
    }
  }

  /// trials/s with `jobs` threads, or 0 if not run.
  [[nodiscard]] double rate(int jobs) const {
    const auto it = rates_.find(jobs);
    return it == rates_.end() ? 0.0 : it->second;
  }

 private:
  std::map<int, double> rates_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  ScalingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  if (reporter.rate(1) > 0.0 && reporter.rate(2) > 0.0) {
    std::printf("trials/s: jobs 1 %.17g, jobs 2 %.17g; speed-up jobs 2 / jobs 1 = %.17g\n",
                reporter.rate(1), reporter.rate(2), reporter.rate(2) / reporter.rate(1));
  }
  return 0;
}
