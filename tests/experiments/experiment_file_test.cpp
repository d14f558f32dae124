// experiments/experiment_file.cpp: the [report] trace_trials and snapshot_trials keys, read from
// the file and from --set, and checked against the experiment's trial numbering.

#include "experiments/experiment_file.h"

#include "engine/input_error.h"
#include "tests/experiments/test_files.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

/// An experiment of 2 objects x 3 K_L values x 2 trials = 12 trials, ending with `report`.
fs::path write_experiment(const TempDir& dir, const std::string& report) {
  const fs::path file = dir.path() / "trace_keys.toml";
  std::ofstream out(file);
  out << "[experiment]\ntrials_per_group = 2\n\n"
         "[sweep]\n\"object.card\" = [\"egg\", \"tomato\"]\n\"policy.K_L\" = [0.3, 1.3, 3.0]\n\n"
         "[report]\n"
      << report << "\n";
  return file;
}

/// The InputError text of loading `file` with `overrides`, or "" if it loads.
std::string load_error(const fs::path& file, const std::vector<std::string>& overrides = {}) {
  try {
    (void)load_experiment(file, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TraceTrials, ReadsTheListedTrials) {
  const TempDir dir;
  const ExperimentFile e = load_experiment(write_experiment(dir, "trace_trials = [0, 11, 4]"), {});
  EXPECT_EQ(e.trace_trials, (std::vector<std::uint64_t>{0, 11, 4}));
  EXPECT_EQ(e.trace_trials_dropped, "");
  EXPECT_TRUE(load_experiment(write_experiment(dir, "trace_trials = []"), {}).trace_trials.empty());
  EXPECT_TRUE(load_experiment(write_experiment(dir, ""), {}).trace_trials.empty());
}

TEST(TraceTrials, ErrorsNameTheFileLineKeyAndValue) {
  const TempDir dir;
  struct Case {
    std::string report;
    std::string value;  ///< what the message must quote
    std::string why;
  };
  const std::vector<Case> cases = {
      {"trace_trials = 3", "", "expected a list of trial indices"},
      {"trace_trials = [1, 1.5]", "1.5", "expected a trial index (an integer >= 0)"},
      {"trace_trials = [\"two\"]", "'two'", "expected a trial index"},
      {"trace_trials = [-1]", "-1", "expected a trial index"},
      {"trace_trials = [0, 12]", "12", "no such trial; the experiment has 12 trials"},
      {"trace_trials = [3, 3]", "3", "listed twice"},
  };
  for (const Case& c : cases) {
    const fs::path file = write_experiment(dir, c.report);
    const std::string error = load_error(file);
    // The key is on line 9, after [report].
    EXPECT_NE(error.find(file.string() + ":9: report.trace_trials: " + c.value), std::string::npos)
        << c.report << " -> " << error;
    EXPECT_NE(error.find(c.why), std::string::npos) << c.report << " -> " << error;
  }
}

TEST(TraceTrials, SetReplacesTheListAndIsCheckedAgainstTheNewNumbering) {
  const TempDir dir;
  const fs::path file = write_experiment(dir, "trace_trials = [11]");
  // One trial per group: 6 trials, so 5 is the last one.
  const ExperimentFile e =
      load_experiment(file, {"report.trace_trials=[5, 0]", "experiment.trials_per_group=1"});
  EXPECT_EQ(e.trace_trials, (std::vector<std::uint64_t>{5, 0}));
  EXPECT_NE(e.text.find("report.trace_trials = [5, 0]"), std::string::npos);  // echoed
  const std::string error =
      load_error(file, {"report.trace_trials=[6]", "experiment.trials_per_group=1"});
  EXPECT_NE(error.find("--set: report.trace_trials: 6: no such trial; the experiment has 6 trials"),
            std::string::npos)
      << error;
  EXPECT_NE(load_error(file, {"report.trace_trials=[1,1]"}).find("1: listed twice"),
            std::string::npos);
  EXPECT_NE(load_error(file, {"report.trace_trials=egg"}).find("expected a list"),
            std::string::npos);
  EXPECT_TRUE(load_experiment(file, {"report.trace_trials=[]"}).trace_trials.empty());
}

TEST(TraceTrials, FileIndicesAreDroppedWhenOverridesRenumberTheTrials) {
  const TempDir dir;
  const fs::path file = write_experiment(dir, "trace_trials = [1, 11]");
  for (const std::string& renumber : {std::string("experiment.trials_per_group=1"),
                                      std::string("object.card=egg"),
                                      std::string("policy.K_L=[0.3, 1.3]")}) {
    const ExperimentFile e = load_experiment(file, {renumber});
    EXPECT_TRUE(e.trace_trials.empty()) << renumber;
    const std::string dropped = file.string() + ":9: report.trace_trials = [1, 11] not traced";
    EXPECT_NE(e.trace_trials_dropped.find(dropped), std::string::npos)
        << renumber << " -> " << e.trace_trials_dropped;
  }
  // New values on an axis of the same length, or another seed, keep the numbering.
  EXPECT_EQ(load_experiment(file, {"policy.K_L=[0.5, 1, 2]", "experiment.seed=3"}).trace_trials,
            (std::vector<std::uint64_t>{1, 11}));
}

TEST(SnapshotTrials, AreReadCheckedAndDroppedAsTraceTrialsAre) {
  const TempDir dir;
  EXPECT_NE(load_error(write_experiment(dir, "snapshot_trials = [12]")).find(
                ":9: report.snapshot_trials: 12: no such trial; the experiment has 12 trials"),
            std::string::npos);
  const fs::path file = write_experiment(dir, "trace_trials = [2]\nsnapshot_trials = [0, 11]");
  const ExperimentFile e = load_experiment(file, {});
  EXPECT_EQ(e.snapshot_trials, (std::vector<std::uint64_t>{0, 11}));
  EXPECT_EQ(e.trace_trials, (std::vector<std::uint64_t>{2}));
  EXPECT_NE(load_error(file, {"report.snapshot_trials=[4, 4]"}).find("report.snapshot_trials: 4: listed twice"),
            std::string::npos);
  const ExperimentFile renumbered = load_experiment(file, {"object.card=egg"});
  EXPECT_TRUE(renumbered.snapshot_trials.empty());
  EXPECT_NE(renumbered.snapshot_trials_dropped.find("report.snapshot_trials = [0, 11] not drawn"), std::string::npos)
      << renumbered.snapshot_trials_dropped;
  EXPECT_EQ(load_experiment(file, {"object.card=egg", "report.snapshot_trials=[5]"}).snapshot_trials,
            (std::vector<std::uint64_t>{5}));
}

}  // namespace
}  // namespace griplab::experiments
