#include "tests/experiments/test_files.h"
#include "experiments/sweep_runner.h"

#include "engine/input_error.h"
#include "experiments/report_writers.h"
#include "experiments/result_store.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;
using engine::Outcome;

// --- a fake experiment ----------------------------------------------------------------------

/// splitmix64: the fake's "physics", a pure function of its input.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A uniform double in [0, 1) from 53 bits of `h`.
double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1p-53; }

/// 2 objects x 2 policies x 3 values of K_L = 12 groups, trial i in group i % 12. Rows come
/// from a hash of (master seed, trial): about 4 % invalid, and every trial with i % 97 == 13
/// throws. `before_trial` (if set) runs first in every run(), e.g. to kill the process.
class FakeSource final : public TrialSource {
 public:
  FakeSource(std::uint64_t trials, std::uint64_t seed,
             std::function<void(std::uint64_t)> before_trial = {}, std::chrono::microseconds work = {})
      : trials_(trials), seed_(seed), before_trial_(std::move(before_trial)), work_(work) {}

  [[nodiscard]] std::string name() const override { return "fake_sweep"; }
  [[nodiscard]] std::uint64_t trial_count() const override { return trials_; }
  [[nodiscard]] std::uint64_t master_seed() const override { return seed_; }
  [[nodiscard]] std::vector<std::string> parameter_keys() const override {
    return {"policy.K_L", "object.mu", "object.mesh"};
  }
  [[nodiscard]] std::vector<std::string> swept_keys() const override { return {"policy.K_L"}; }

  [[nodiscard]] TrialRow run(std::uint64_t trial) const override {
    if (before_trial_) before_trial_(trial);
    if (work_.count() > 0) std::this_thread::sleep_for(work_);
    if (trial % 97 == 13) throw std::runtime_error("solver diverged at trial " + std::to_string(trial));
    static constexpr const char* kObjects[] = {"tomato", "egg, boiled"};
    static constexpr const char* kPolicies[] = {"lgc", "open_loop"};
    static constexpr double kGains[] = {0.5, 1.0, 1.5};
    TrialRow row;
    row.trial = trial;
    row.group = trial % 12;
    row.seed = mix(seed_ ^ mix(trial));
    row.object = kObjects[row.group / 6];
    row.policy = kPolicies[row.group / 3 % 2];
    const double k_l = kGains[row.group % 3];
    const std::uint64_t h1 = mix(row.seed);
    const std::uint64_t h2 = mix(h1);
    const double mu = 0.3 + 0.4 * unit(h1);
    row.parameters = {{"policy.K_L", false, k_l, ""},
                      {"object.mu", false, mu, ""},
                      {"object.mesh", true, 0.0, row.object + ".obj"}};
    engine::TrialMetrics& m = row.metrics;
    m.peak_grip_N = k_l * (1.0 + unit(h2));
    m.final_grip_N = 0.8 * m.peak_grip_N;
    m.peak_contact_N = 1.1 * m.peak_grip_N;
    m.slipped = unit(h2 ^ 1) > k_l * mu * 1.5;
    m.damaged = m.peak_contact_N > 2.9;
    m.slip_mm = m.slipped ? 30.0 * unit(h1 ^ 2) : 0.1 * unit(h1 ^ 3);
    m.lift_mm = m.slipped ? 0.0 : 100.0;
    m.sim_s = 3.0;
    if (unit(h2 ^ 4) < 0.04) m.invalid_reason = "NaN in \"contact\", step " + std::to_string(h1 % 1000);
    row.outcome = engine::classify(m);
    return row;
  }

 private:
  std::uint64_t trials_;
  std::uint64_t seed_;
  std::function<void(std::uint64_t)> before_trial_;
  std::chrono::microseconds work_;
};

constexpr std::uint64_t kTrials = 600;
constexpr std::uint64_t kSeed = 20240501;

// --- helpers --------------------------------------------------------------------------------

using test::TempDir;

using test::read_file;

RunOptions options_for(const fs::path& out, unsigned jobs) {
  RunOptions options;
  options.out_dir = out;
  options.jobs = jobs;
  options.quiet = true;
  options.experiment_text = "name = \"fake_sweep\"\ntrials = 600\n";
  return options;
}

/// trials.csv of a run directory without the wall_s column (the comparable part).
std::string csv_without_wall(const fs::path& run_dir) {
  const ResultStore store = ResultStore::open(run_dir / ResultStore::kFileName);
  const fs::path file = run_dir / "trials_nowall.csv";
  write_trials_csv(store, file, WallTime::omit);
  return read_file(file);
}

/// The reference: all trials, one thread, in one go.
std::string reference_csv(const fs::path& root) {
  const fs::path dir = root / "reference";
  (void)run_sweep(FakeSource(kTrials, kSeed), options_for(dir, 1));
  return csv_without_wall(dir);
}

std::uint64_t count_lines(const std::string& text) {
  return static_cast<std::uint64_t>(std::count(text.begin(), text.end(), '\n'));
}

// --- tests ----------------------------------------------------------------------------------

TEST(SweepRunner, WritesEveryOutput) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const RunSummary summary = run_sweep(FakeSource(kTrials, kSeed), options_for(out, 2));
  EXPECT_EQ(summary.exit_code(), 0);
  EXPECT_FALSE(summary.interrupted);
  EXPECT_EQ(summary.trial_count, kTrials);
  EXPECT_EQ(summary.shard_trials, kTrials);
  EXPECT_EQ(summary.finished, kTrials);
  EXPECT_EQ(summary.resumed, 0u);
  EXPECT_EQ(summary.threw, 7u);  // 13, 110, 207, 304, 401, 498, 595
  EXPECT_GT(summary.invalid, summary.threw);
  for (const char* file : {"results.sqlite", "trials.csv", "summary.json", "summary.md",
                           "plots/outcomes.gp", "plots/success_vs_policy.K_L.dat"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  const std::string csv = read_file(out / "trials.csv");
  EXPECT_EQ(count_lines(csv), 1 + kTrials);  // no comment line, one line per trial
  EXPECT_NE(csv.find("\n13,,,,,,,,invalid,0,0,0,0,0,0,0,0,"), std::string::npos);
  EXPECT_NE(csv.find("exception: solver diverged at trial 13\n"), std::string::npos);
  const nlohmann::json summary_json = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(summary_json["groups"].size(), 12u);
  EXPECT_EQ(summary_json["comparisons"].size(), 6u);  // 2 objects x 3 gains, lgc vs open_loop
  EXPECT_EQ(summary_json["context"]["trials_without_group"], 7);
}

TEST(SweepRunner, SameTrialsWhateverTheThreadCount) {
  TempDir dir;
  const std::string reference = reference_csv(dir.path());
  EXPECT_EQ(count_lines(reference), 1 + kTrials);
  for (const unsigned jobs : {2u, 8u}) {
    const fs::path out = dir.path() / ("jobs" + std::to_string(jobs));
    (void)run_sweep(FakeSource(kTrials, kSeed, {}, std::chrono::microseconds(50)), options_for(out, jobs));
    EXPECT_EQ(csv_without_wall(out), reference) << jobs << " jobs";
  }
}

TEST(SweepRunner, ShardsMergedEqualAnUnshardedRun) {
  TempDir dir;
  const std::string reference = reference_csv(dir.path());
  std::vector<fs::path> shards;
  std::uint64_t total = 0;
  for (std::uint64_t i = 0; i < 3; ++i) {
    RunOptions options = options_for(dir.path() / ("shard" + std::to_string(i)), 2);
    options.shard_index = i;
    options.shard_count = 3;
    const RunSummary summary = run_sweep(FakeSource(kTrials, kSeed), options);
    EXPECT_EQ(summary.shard_trials, kTrials / 3);
    EXPECT_EQ(summary.finished, kTrials / 3);
    total += summary.finished;
    shards.push_back(options.out_dir);
    // Each shard holds only its own trials.
    const ResultStore store = ResultStore::open(options.out_dir / ResultStore::kFileName);
    store.for_each_finished_trial([&](std::uint64_t trial) { EXPECT_EQ(trial % 3, i); });
  }
  EXPECT_EQ(total, kTrials);
  const fs::path merged = dir.path() / "merged";
  const RunSummary summary = merge_runs(merged, {shards[2], shards[0], shards[1]}, /*quiet=*/true);
  EXPECT_EQ(summary.finished, kTrials);
  EXPECT_EQ(csv_without_wall(merged), reference);
  EXPECT_TRUE(fs::exists(merged / "summary.json"));
  EXPECT_EQ(ResultStore::open(merged / ResultStore::kFileName).meta().shard_count, 1u);
}

TEST(SweepRunner, MergeRefusesOverlapsAndOtherExperiments) {
  TempDir dir;
  const auto run_shard = [&](const std::string& name, std::uint64_t index, std::uint64_t count,
                             std::uint64_t seed) {
    RunOptions options = options_for(dir.path() / name, 2);
    options.shard_index = index;
    options.shard_count = count;
    (void)run_sweep(FakeSource(60, seed), options);
    return options.out_dir;
  };
  const fs::path a = run_shard("a", 0, 2, kSeed);
  const fs::path b = run_shard("b", 0, 3, kSeed);  // overlaps a at trials 0, 6, 12, ...
  const fs::path c = run_shard("c", 1, 2, kSeed + 1);
  const fs::path out = dir.path() / "out";
  const auto message_of = [&](const std::vector<fs::path>& shards) {
    try {
      (void)merge_runs(out, shards, true);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of({a, a}).find("are both shard 0/2"), std::string::npos);
  EXPECT_NE(message_of({a, b}).find("trial 0 of " + b.string() + " is also in an earlier shard"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out / ResultStore::kFileName));  // no half-merged store left
  EXPECT_NE(message_of({a, c}).find("master seed: stored 20240501, wanted 20240502"), std::string::npos);
  EXPECT_NE(message_of({a, dir.path() / "missing"}).find("no result store"), std::string::npos);
  EXPECT_NE(message_of({}).find("no shard"), std::string::npos);
}

TEST(SweepRunner, ResumeAfterSigkillFinishesEveryTrialOnce) {
  TempDir dir;
  const std::string reference = reference_csv(dir.path());
  const fs::path out = dir.path() / "killed";
  constexpr std::uint64_t kKillAt = 250;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Four threads with trials in flight; the one that reaches trial 250 kills the process.
    const FakeSource killer(kTrials, kSeed, [](std::uint64_t trial) {
      if (trial == kKillAt) raise(SIGKILL);
    }, std::chrono::microseconds(200));
    try {
      (void)run_sweep(killer, options_for(out, 4));
    } catch (...) {
    }
    _exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(WTERMSIG(status), SIGKILL);
  std::uint64_t survived = 0;
  {
    const ResultStore store = ResultStore::open(out / ResultStore::kFileName);
    survived = store.row_count();
  }
  EXPECT_GT(survived, 0u);
  EXPECT_LT(survived, kKillAt + 4);  // at most the 3 other in-flight trials got past 250
  EXPECT_FALSE(fs::exists(out / "trials.csv"));  // the killed run never wrote its reports

  RunOptions resume = options_for(out, 3);
  resume.resume = true;
  const RunSummary summary = run_sweep(FakeSource(kTrials, kSeed), resume);
  EXPECT_EQ(summary.resumed, survived);
  EXPECT_EQ(summary.finished, kTrials);
  EXPECT_EQ(csv_without_wall(out), reference);  // every trial exactly once
  std::printf("[ info     ] %llu of %llu trials survived the SIGKILL\n",
              static_cast<unsigned long long>(survived), static_cast<unsigned long long>(kTrials));
}

TEST(SweepRunner, ResumeAfterExternalKillAtAnyMoment) {
  TempDir dir;
  const std::string reference = reference_csv(dir.path());
  const fs::path out = dir.path() / "killed";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      (void)run_sweep(FakeSource(kTrials, kSeed, {}, std::chrono::microseconds(2000)), options_for(out, 4));
    } catch (...) {
    }
    _exit(0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  RunOptions resume = options_for(out, 2);
  resume.resume = true;
  const RunSummary summary = run_sweep(FakeSource(kTrials, kSeed), resume);
  EXPECT_LT(summary.resumed, kTrials);
  EXPECT_EQ(summary.finished, kTrials);
  EXPECT_EQ(csv_without_wall(out), reference);
}

TEST(SweepRunner, InterruptFinishesInFlightTrialsAndExits130) {
  TempDir dir;
  const std::string reference = reference_csv(dir.path());
  const fs::path out = dir.path() / "interrupted";
  std::atomic<bool> interrupt{false};
  RunOptions options = options_for(out, 4);
  options.interrupt = &interrupt;
  const FakeSource source(kTrials, kSeed, [&](std::uint64_t trial) {
    if (trial == 100) interrupt = true;  // what the CLI's SIGINT handler does
  });
  const RunSummary first = run_sweep(source, options);
  EXPECT_TRUE(first.interrupted);
  EXPECT_EQ(first.exit_code(), 130);
  EXPECT_GT(first.finished, 100u);  // trial 100 itself was in flight and is recorded
  EXPECT_LT(first.finished, kTrials);
  // The reports describe what was finished.
  EXPECT_EQ(count_lines(read_file(out / "trials.csv")), 1 + first.finished);
  const nlohmann::json json = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(json["context"]["trials_finished"], first.finished);
  {
    const ResultStore store = ResultStore::open(out / ResultStore::kFileName);
    const std::vector<std::uint64_t> done = store.finished_trials();
    EXPECT_TRUE(std::binary_search(done.begin(), done.end(), 100u));
  }
  interrupt = false;
  options.resume = true;
  const RunSummary second = run_sweep(FakeSource(kTrials, kSeed), options);
  EXPECT_FALSE(second.interrupted);
  EXPECT_EQ(second.exit_code(), 0);
  EXPECT_EQ(second.resumed, first.finished);
  EXPECT_EQ(csv_without_wall(out), reference);
}

TEST(SweepRunner, ResumeRefusesADifferentRun) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  (void)run_sweep(FakeSource(60, kSeed), options_for(out, 2));
  const auto message_of = [&](const TrialSource& source, RunOptions options) {
    options.resume = true;
    try {
      (void)run_sweep(source, options);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const std::string seed = message_of(FakeSource(60, kSeed + 1), options_for(out, 2));
  EXPECT_NE(seed.find("--resume: "), std::string::npos) << seed;
  EXPECT_NE(seed.find("master seed: stored 20240501, wanted 20240502"), std::string::npos) << seed;
  EXPECT_NE(seed.find("choose another --out"), std::string::npos) << seed;
  EXPECT_EQ(seed.find('\n'), std::string::npos);
  RunOptions edited = options_for(out, 2);
  edited.experiment_text += "[policy]\nK_L = 2\n";
  EXPECT_NE(message_of(FakeSource(60, kSeed), edited).find("experiment text differs"), std::string::npos);
  RunOptions shard = options_for(out, 2);
  shard.shard_index = 1;
  shard.shard_count = 2;
  EXPECT_NE(message_of(FakeSource(60, kSeed), shard).find("shard: stored 0/1, wanted 1/2"), std::string::npos);
  // The refused attempts changed nothing.
  EXPECT_EQ(ResultStore::open(out / ResultStore::kFileName).row_count(), 60u);
}

TEST(SweepRunner, ExistingRunNeedsResume) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  (void)run_sweep(FakeSource(30, kSeed), options_for(out, 1));
  try {
    (void)run_sweep(FakeSource(30, kSeed), options_for(out, 1));
    FAIL() << "overwrote a run";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("--resume"), std::string::npos) << message;
    EXPECT_NE(message.find("another --out"), std::string::npos) << message;
  }
  // Resuming a complete run runs nothing and rewrites the reports.
  RunOptions options = options_for(out, 1);
  options.resume = true;
  const RunSummary summary = run_sweep(FakeSource(30, kSeed), options);
  EXPECT_EQ(summary.resumed, 30u);
  EXPECT_EQ(summary.finished, 30u);
}

TEST(SweepRunner, ResumeWithoutStoreStartsAFreshRun) {
  TempDir dir;
  RunOptions options = options_for(dir.path() / "new", 2);
  options.resume = true;
  const RunSummary summary = run_sweep(FakeSource(30, kSeed), options);
  EXPECT_EQ(summary.resumed, 0u);
  EXPECT_EQ(summary.finished, 30u);
}

TEST(SweepRunner, BadOutDirIsAOneLineInputError) {
  TempDir dir;
  const fs::path file = dir.path() / "a_file";
  std::ofstream(file) << "x";
  for (const fs::path& out : {file, file / "sub", fs::path()}) {
    try {
      (void)run_sweep(FakeSource(10, kSeed), options_for(out, 1));
      FAIL() << "ran into " << out;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      EXPECT_EQ(message.rfind("--out", 0), 0u) << message;
      EXPECT_NE(message.find(out.string()), std::string::npos) << message;
    }
  }
}

TEST(SweepRunner, MalformedShardIsAnInputError) {
  TempDir dir;
  RunOptions options = options_for(dir.path() / "run", 1);
  options.shard_index = 3;
  options.shard_count = 3;
  EXPECT_THROW((void)run_sweep(FakeSource(10, kSeed), options), InputError);
  options.shard_index = 0;
  options.shard_count = 0;
  EXPECT_THROW((void)run_sweep(FakeSource(10, kSeed), options), InputError);
}

TEST(SweepRunner, ShardWithFewerTrialsThanShards) {
  TempDir dir;
  RunOptions options = options_for(dir.path() / "run", 4);
  options.shard_index = 4;
  options.shard_count = 5;
  const RunSummary summary = run_sweep(FakeSource(3, kSeed), options);  // trials 0..2: none in 4/5
  EXPECT_EQ(summary.shard_trials, 0u);
  EXPECT_EQ(summary.finished, 0u);
  EXPECT_TRUE(fs::exists(options.out_dir / "summary.json"));
}

}  // namespace
}  // namespace griplab::experiments
