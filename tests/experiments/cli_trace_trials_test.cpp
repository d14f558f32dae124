// `[report] trace_trials` through the real command line (experiments/main.cpp): `griplab run`
// traces the listed trials after the sweep (and after --resume), never in a shard, without
// changing trials.csv; `griplab trace` with several --trial writes the same overlay.
// Runs the smoke experiment cut to two trials (the tomato at K_L = 0.3 and 1.3).

#include "tests/experiments/griplab_cli.h"
#include "tests/experiments/test_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;

using test::kGriplab;
using test::read_file;
using test::run_griplab;
using test::TempDir;
using test::without_column;

const std::set<std::string> kTwoTraces = {"trial-0.csv", "trial-1.csv"};

/// `griplab run smoke` on two trials into `out`, with `extra` arguments.
int run_two_trials(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"run",   "smoke",   "--set", "object.card=tomato",
                                   "--set", "policy.K_L=[0.3,1.3]", "--jobs", "2",
                                   "--quiet", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_griplab(args);
}

/// The names of the files in `dir` (empty if there is no such directory).
std::set<std::string> file_names(const fs::path& dir) {
  std::set<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

TEST(CliTraceTrials, RunTracesTheTrialsAfterTheSweepAndKeepsTrialsCsv) {
  ASSERT_TRUE(fs::is_regular_file(kGriplab)) << kGriplab << " is not built";
  const TempDir dir;
  const fs::path plain = dir.path() / "plain";
  const fs::path traced = dir.path() / "traced";
  ASSERT_EQ(run_two_trials(plain), 0);
  ASSERT_EQ(run_two_trials(traced, {"--set", "report.trace_trials=[1,0]"}), 0);

  EXPECT_EQ(without_column(read_file(traced / "trials.csv"), "wall_s"),
            without_column(read_file(plain / "trials.csv"), "wall_s"));
  EXPECT_FALSE(fs::exists(plain / "traces"));
  EXPECT_EQ(file_names(traced / "traces"), kTwoTraces);
  std::set<std::string> plots = file_names(plain / "plots");
  plots.insert("traces.gp");
  if (fs::exists(traced / "plots" / "traces.svg")) {
    plots.insert({"traces.svg", "traces.png"});
  }
  EXPECT_EQ(file_names(traced / "plots"), plots);  // the sweep's figures, and the overlay
}

TEST(CliTraceTrials, ResumeTracesAgain) {
  ASSERT_TRUE(fs::is_regular_file(kGriplab)) << kGriplab << " is not built";
  const TempDir dir;
  const fs::path traced = dir.path() / "traced";
  ASSERT_EQ(run_two_trials(traced, {"--set", "report.trace_trials=[1,0]"}), 0);
  const std::string csv = read_file(traced / "trials.csv");
  // --resume runs no trial, so trials.csv stays byte for byte, and traces again.
  fs::remove_all(traced / "traces");
  ASSERT_EQ(run_two_trials(traced, {"--set", "report.trace_trials=[1,0]", "--resume"}), 0);
  EXPECT_EQ(read_file(traced / "trials.csv"), csv);
  EXPECT_EQ(file_names(traced / "traces"), kTwoTraces);
}

TEST(CliTraceTrials, ShardTracesNothing) {
  ASSERT_TRUE(fs::is_regular_file(kGriplab)) << kGriplab << " is not built";
  const TempDir dir;
  ASSERT_EQ(run_two_trials(dir.path(), {"--set", "report.trace_trials=[0]", "--shard", "0/2"}), 0);
  EXPECT_TRUE(fs::exists(dir.path() / "trials.csv"));
  EXPECT_FALSE(fs::exists(dir.path() / "traces"));
  EXPECT_FALSE(fs::exists(dir.path() / "plots" / "traces.gp"));
}

TEST(CliTraceTrials, BadIndexIsAnInputError) {
  ASSERT_TRUE(fs::is_regular_file(kGriplab)) << kGriplab << " is not built";
  const TempDir dir;
  EXPECT_EQ(run_two_trials(dir.path() / "run", {"--set", "report.trace_trials=[2]"}), 2);
  EXPECT_FALSE(fs::exists(dir.path() / "run" / "trials.csv"));  // refused before running
}

TEST(CliTraceTrials, TraceWithSeveralTrialsWritesTheOverlay) {
  ASSERT_TRUE(fs::is_regular_file(kGriplab)) << kGriplab << " is not built";
  const TempDir dir;
  const std::vector<std::string> smoke = {"trace", "smoke", "--set", "object.card=tomato",
                                          "--set", "policy.K_L=[0.3,1.3]", "--out",
                                          dir.path().string()};
  std::vector<std::string> args = smoke;
  args.insert(args.end(), {"--trial", "0", "--trial", "1"});
  ASSERT_EQ(run_griplab(args), 0);
  EXPECT_EQ(file_names(dir.path() / "traces"), kTwoTraces);
  EXPECT_TRUE(fs::exists(dir.path() / "plots" / "traces.gp"));

  args = smoke;
  args.insert(args.end(), {"--trial", "0", "--trial", "2"});
  EXPECT_EQ(run_griplab(args), 2);  // trial 2 does not exist
}

}  // namespace
}  // namespace griplab::experiments
