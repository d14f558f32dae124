// Every experiment file shipped in experiments/ loads and checks (as `griplab check` does),
// and the trials that the files' comments and `[report] trace_trials` name are the groups
// they say: the figures of the LGC experiments depend on that numbering.

#include "experiments/experiment.h"
#include "experiments/experiment_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;

const fs::path kExperimentsDir = fs::path(GRIPLAB_SOURCE_DIR) / "experiments";

std::vector<fs::path> shipped_files() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kExperimentsDir)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The shared YCB scans, which the ycb_* object cards read; a fresh clone without them runs
/// every experiment but those.
const fs::path kYcbDir = fs::path(GRIPLAB_SOURCE_DIR) / ".." / "shared" / "meshes" / "ycb";

bool needs_absent_ycb_scans(const fs::path& file) {
  if (fs::is_directory(kYcbDir)) return false;
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find("\"ycb_") != std::string::npos;
}

Experiment load(const std::string& name) {
  return Experiment(load_experiment(kExperimentsDir / (name + ".toml"), {}));
}

TEST(ShippedExperiments, AreThere) { EXPECT_GE(shipped_files().size(), 6u); }

// One test per file, so that the suites' runner spreads them over its jobs (each loads and
// checks every mesh its objects use).
class ShippedFile : public ::testing::TestWithParam<fs::path> {};

TEST_P(ShippedFile, LoadsWithItsTracedAndDrawnTrialsInRange) {
  const fs::path& file = GetParam();
  if (needs_absent_ycb_scans(file)) GTEST_SKIP() << kYcbDir.string() << " is absent";
  const Experiment experiment(load_experiment(file, {}));  // throws on any bad key or value
  EXPECT_GT(experiment.trial_count(), 0u);
  EXPECT_FALSE(experiment.file().description.empty());
  for (const std::uint64_t trial : experiment.file().trace_trials) EXPECT_LT(trial, experiment.trial_count());
  for (const std::uint64_t trial : experiment.file().snapshot_trials) EXPECT_LT(trial, experiment.trial_count());
  const ResolvedTrial last = experiment.resolve(experiment.trial_count() - 1);
  EXPECT_EQ(last.group + 1, experiment.file().group_count());
}

INSTANTIATE_TEST_SUITE_P(Experiments, ShippedFile, ::testing::ValuesIn(shipped_files()),
                         [](const ::testing::TestParamInfo<fs::path>& param) {
                           std::string name = param.param.stem().string();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

TEST(ShippedExperiments, SlipPreventionTracesOneTrialOfEachPolicy) {
  const Experiment experiment = load("slip_prevention");
  EXPECT_EQ(experiment.file().trace_trials, (std::vector<std::uint64_t>{0, 100, 200}));
  EXPECT_EQ(experiment.resolve(0).policy_name, "load_grip_filter");
  EXPECT_EQ(experiment.resolve(100).policy_name, "proportional");
  EXPECT_EQ(experiment.resolve(200).policy_name, "open_loop");
  EXPECT_EQ(experiment.resolve(0).controller_name, "ideal");  // Table I's set-up (kl_sweep)
  EXPECT_EQ(load("kl_sweep").resolve(0).controller_name, "ideal");
}

TEST(ShippedExperiments, CupFillTracesOneTrialOfEachGroup) {
  const Experiment experiment = load("cup_fill");
  EXPECT_EQ(experiment.file().trace_trials, (std::vector<std::uint64_t>{0, 10, 20, 30}));
  const char* policies[] = {"load_grip_filter", "open_loop", "load_grip_filter", "open_loop"};
  for (std::uint64_t i = 0; i < 4; ++i) {
    const ResolvedTrial r = experiment.resolve(10 * i);
    EXPECT_EQ(r.group, i);
    EXPECT_EQ(r.policy_name, policies[i]) << "trial " << 10 * i;
  }
}

}  // namespace
}  // namespace griplab::experiments
