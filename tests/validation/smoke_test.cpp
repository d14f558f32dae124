// experiments/smoke.toml through the sweep runner, checked on its summary.json.

#include "experiments/experiment.h"
#include "experiments/sweep_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include <unistd.h>

namespace griplab::experiments {
namespace {

TEST(Smoke, SlipsHoldsAndCrushesAsTheGainSays) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("griplab-smoke-" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const Experiment e(load_experiment(
      std::filesystem::path(GRIPLAB_SOURCE_DIR) / "experiments" / "smoke.toml", {}));
  RunOptions options;
  options.out_dir = out;
  options.jobs = 2;
  options.quiet = true;
  options.experiment_text = e.file().text;
  const RunSummary run = run_sweep(e, options);
  ASSERT_EQ(run.finished, e.trial_count());

  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_EQ(summary["groups"].size(), 6u);
  for (const auto& g : summary["groups"]) {
    const double k_l = g["key"]["policy.K_L"].get<double>();
    const auto& outcomes = g["outcomes"];
    SCOPED_TRACE(testing::Message() << g["key"].dump());
    EXPECT_EQ(outcomes["invalid"].get<int>(), 0);
    if (k_l < 1.0) {
      EXPECT_EQ(outcomes["slipped"].get<int>(), 1);
    } else if (k_l < 2.0) {
      EXPECT_EQ(outcomes["held"].get<int>(), 1);
    } else {
      EXPECT_EQ(outcomes["damaged"].get<int>(), 1);
    }
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace griplab::experiments
