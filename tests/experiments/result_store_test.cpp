#include "tests/experiments/test_files.h"
#include "experiments/result_store.h"

#include "engine/input_error.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;

/// A fresh directory under the build tree, removed at the end of the test.
using test::TempDir;

StoreMeta test_meta() {
  StoreMeta meta;
  meta.experiment = "store_test";
  meta.master_seed = 0xfeedfacecafebeefULL;
  meta.trial_count = 1000;
  meta.parameter_keys = {"policy.K_L", "object.mesh"};
  meta.swept_keys = {"policy.K_L"};
  meta.measure_keys = {"hold_force_balance", "cone \"ratio\""};
  meta.experiment_text = "[policy]\nK_L = 1.0\n";
  meta.shard_index = 1;
  meta.shard_count = 3;
  return meta;
}

TrialRow test_row(std::uint64_t trial) {
  TrialRow row;
  row.trial = trial;
  row.group = trial % 7;
  row.seed = std::numeric_limits<std::uint64_t>::max() - trial;  // above 2^63: stored as int64
  row.object = trial % 2 == 0 ? "tomato" : "paper cup, \"filled\"";
  row.policy = "lgc";
  row.parameters = {{"policy.K_L", false, 0.1 * static_cast<double>(trial), ""},
                    {"object.mesh", true, 0.0, "meshes/tomato.obj"}};
  row.outcome = trial % 3 == 0 ? engine::Outcome::slipped : engine::Outcome::held;
  row.metrics.slipped = trial % 3 == 0;
  row.metrics.damaged = trial % 5 == 0;
  row.metrics.peak_grip_N = 1.0 / (1.0 + static_cast<double>(trial));
  row.metrics.final_grip_N = -0.0;
  row.metrics.peak_contact_N = std::numeric_limits<double>::infinity();
  row.metrics.slip_mm = std::numeric_limits<double>::denorm_min();
  row.metrics.lift_mm = 1e300;
  row.metrics.sim_s = 2.5;
  row.metrics.measures = {1e-5 * static_cast<double>(trial), -0.0};
  row.wall_s = 0.001 * static_cast<double>(trial);
  return row;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void expect_same_row(const TrialRow& a, const TrialRow& b) {
  EXPECT_EQ(a.trial, b.trial);
  EXPECT_EQ(a.group, b.group);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.object, b.object);
  EXPECT_EQ(a.policy, b.policy);
  ASSERT_EQ(a.parameters.size(), b.parameters.size());
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    EXPECT_EQ(a.parameters[i].key, b.parameters[i].key);
    EXPECT_EQ(a.parameters[i].is_text, b.parameters[i].is_text);
    EXPECT_TRUE(same_bits(a.parameters[i].number, b.parameters[i].number));
    EXPECT_EQ(a.parameters[i].text, b.parameters[i].text);
  }
  EXPECT_EQ(a.outcome, b.outcome);
  const engine::TrialMetrics& x = a.metrics;
  const engine::TrialMetrics& y = b.metrics;
  EXPECT_EQ(x.slipped, y.slipped);
  EXPECT_EQ(x.damaged, y.damaged);
  EXPECT_TRUE(same_bits(x.peak_grip_N, y.peak_grip_N));
  EXPECT_TRUE(same_bits(x.final_grip_N, y.final_grip_N));
  EXPECT_TRUE(same_bits(x.peak_contact_N, y.peak_contact_N));
  EXPECT_TRUE(same_bits(x.slip_mm, y.slip_mm));
  EXPECT_TRUE(same_bits(x.lift_mm, y.lift_mm));
  EXPECT_TRUE(same_bits(x.sim_s, y.sim_s));
  EXPECT_TRUE(same_bits(a.wall_s, b.wall_s));
  EXPECT_EQ(x.invalid_reason, y.invalid_reason);
  EXPECT_EQ(x.no_grasp, y.no_grasp);
  ASSERT_EQ(x.measures.size(), y.measures.size());
  for (std::size_t i = 0; i < x.measures.size(); ++i) EXPECT_TRUE(same_bits(x.measures[i], y.measures[i]));
}

TEST(ResultStore, RowsRoundTripBitForBit) {
  TempDir dir;
  const fs::path file = dir.path() / ResultStore::kFileName;
  std::vector<TrialRow> rows;
  for (const std::uint64_t trial : {4u, 1u, 7u, 10u}) rows.push_back(test_row(trial));
  rows[2].outcome = engine::Outcome::invalid;
  rows[2].metrics.invalid_reason = "NaN in contact force\nat step 12";
  rows[3].outcome = engine::Outcome::no_grasp;
  rows[3].metrics.no_grasp = true;
  rows[3].metrics.invalid_reason = "no grasp: the camera saw 0 points of the object";
  {
    ResultStore store = ResultStore::create(file, test_meta());
    for (const TrialRow& row : rows) store.insert(row);
    EXPECT_EQ(store.uncommitted(), rows.size());
    store.commit();
    EXPECT_EQ(store.uncommitted(), 0u);
  }
  const ResultStore store = ResultStore::open(file);
  std::sort(rows.begin(), rows.end(), [](const TrialRow& a, const TrialRow& b) { return a.trial < b.trial; });
  std::size_t i = 0;
  store.for_each_row([&](const TrialRow& row) {
    ASSERT_LT(i, rows.size());
    expect_same_row(row, rows[i++]);
  });
  EXPECT_EQ(i, rows.size());
  EXPECT_EQ(store.row_count(), rows.size());
  EXPECT_EQ(store.finished_trials(), (std::vector<std::uint64_t>{1, 4, 7, 10}));
}

TEST(ResultStore, MeasuresAreNamedColumnsAndOldStoresHaveNone) {
  TempDir dir;
  const fs::path file = dir.path() / ResultStore::kFileName;
  {
    ResultStore store = ResultStore::create(file, test_meta());
    store.insert(test_row(3));
    TrialRow without = test_row(4);
    without.metrics.measures.clear();  // an invalid row made by the runner: no measures
    store.insert(without);
    TrialRow wrong = test_row(5);
    wrong.metrics.measures = {1.0};
    EXPECT_THROW(store.insert(wrong), std::invalid_argument);
    store.commit();
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT hold_force_balance, \"cone \"\"ratio\"\"\" FROM trials_named ORDER BY trial",
                               -1, &s, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_double(s, 0), 1e-5 * 3.0);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_type(s, 0), SQLITE_NULL) << "no measures: NULL";
  sqlite3_finalize(s);
  // A store from before measures existed: no measure_keys in meta.
  ASSERT_EQ(sqlite3_exec(db, "DELETE FROM meta WHERE key = 'measure_keys'", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  const ResultStore old = ResultStore::open(file);
  EXPECT_TRUE(old.meta().measure_keys.empty());
}

TEST(ResultStore, NanReadsBackAsNan) {
  TempDir dir;
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, test_meta());
  TrialRow row = test_row(0);
  row.metrics.slip_mm = std::nan("");
  row.parameters[0].number = std::nan("");
  store.insert(row);
  store.for_each_row([](const TrialRow& read) {
    EXPECT_TRUE(std::isnan(read.metrics.slip_mm));
    EXPECT_FALSE(read.parameters[0].is_text);
    EXPECT_TRUE(std::isnan(read.parameters[0].number));
  });
}

TEST(ResultStore, RowWithoutGroupKeepsOnlyItsOutcome) {
  TempDir dir;
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, test_meta());
  TrialRow row;
  row.trial = 3;
  row.group = kUnknownGroup;
  row.outcome = engine::Outcome::invalid;
  row.metrics.invalid_reason = "exception: boom";
  store.insert(row);
  store.for_each_row([](const TrialRow& read) {
    EXPECT_EQ(read.group, kUnknownGroup);
    EXPECT_EQ(read.seed, 0u);
    EXPECT_TRUE(read.object.empty());
    ASSERT_EQ(read.parameters.size(), 2u);
    EXPECT_EQ(read.parameters[1].key, "object.mesh");
    EXPECT_EQ(read.metrics.invalid_reason, "exception: boom");
  });
}

TEST(ResultStore, MetaSurvivesReopening) {
  TempDir dir;
  const fs::path file = dir.path() / ResultStore::kFileName;
  { const ResultStore created = ResultStore::create(file, test_meta()); }
  const ResultStore store = ResultStore::open(file);
  const StoreMeta& meta = store.meta();
  EXPECT_EQ(meta.experiment, "store_test");
  EXPECT_EQ(meta.master_seed, 0xfeedfacecafebeefULL);
  EXPECT_EQ(meta.trial_count, 1000u);
  EXPECT_EQ(meta.parameter_keys, test_meta().parameter_keys);
  EXPECT_EQ(meta.swept_keys, test_meta().swept_keys);
  EXPECT_EQ(meta.experiment_text, test_meta().experiment_text);
  EXPECT_EQ(meta.shard_index, 1u);
  EXPECT_EQ(meta.shard_count, 3u);
  EXPECT_EQ(experiment_mismatch(meta, test_meta()), "");
}

TEST(ResultStore, MismatchNamesEveryDifferingField) {
  StoreMeta other = test_meta();
  other.master_seed = 2;
  other.experiment_text += "# changed\n";
  other.shard_index = 0;  // shards are not compared
  const std::string mismatch = experiment_mismatch(test_meta(), other);
  const std::string seed = "master seed: stored " + std::to_string(test_meta().master_seed) + ", wanted 2";
  EXPECT_NE(mismatch.find(seed), std::string::npos) << mismatch;
  EXPECT_NE(mismatch.find("resolved experiment text differs"), std::string::npos) << mismatch;
  EXPECT_EQ(mismatch.find("shard"), std::string::npos) << mismatch;
  EXPECT_EQ(mismatch.find("trial count"), std::string::npos) << mismatch;
}

TEST(ResultStore, RefusesDuplicatesAndForeignKeys) {
  TempDir dir;
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, test_meta());
  store.insert(test_row(5));
  EXPECT_THROW(store.insert(test_row(5)), DuplicateTrialError);
  TrialRow wrong = test_row(6);
  wrong.parameters[1].key = "object.shape";
  EXPECT_THROW(store.insert(wrong), std::invalid_argument);
  wrong.parameters.pop_back();
  EXPECT_THROW(store.insert(wrong), std::invalid_argument);
  store.commit();
  EXPECT_EQ(store.row_count(), 1u);  // the failed inserts left nothing behind
}

TEST(ResultStore, InputErrorsNameTheFile) {
  TempDir dir;
  const fs::path file = dir.path() / ResultStore::kFileName;
  try {
    (void)ResultStore::open(file);
    FAIL() << "opened a missing store";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos);
  }
  { std::ofstream(file) << "not a database, just text\n"; }
  EXPECT_THROW((void)ResultStore::open(file), InputError);
  EXPECT_THROW((void)ResultStore::create(file, test_meta()), InputError);
}

TEST(ResultStore, SecondOpenerIsTurnedAway) {
  TempDir dir;
  const fs::path file = dir.path() / ResultStore::kFileName;
  const ResultStore first = ResultStore::create(file, test_meta());
  try {
    (void)ResultStore::open(file);
    FAIL() << "two stores on one file";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("another griplab process"), std::string::npos) << error.what();
  }
}

TEST(ResultStore, UsesWriteAheadLog) {
  TempDir dir;
  const fs::path file = dir.path() / ResultStore::kFileName;
  {
    ResultStore store = ResultStore::create(file, test_meta());
    store.insert(test_row(1));
    store.commit();
    EXPECT_TRUE(fs::exists(fs::path(file.string() + "-wal")));
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &stmt, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(stmt), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0)), "wal");
  sqlite3_finalize(stmt);
  sqlite3_close(db);
}

/// SQLite's own consistency check of a closed store file.
std::string integrity_check(const fs::path& file) {
  sqlite3* db = nullptr;
  sqlite3_open(file.c_str(), &db);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &stmt, nullptr);
  std::string result = sqlite3_step(stmt) == SQLITE_ROW
                           ? reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0))
                           : sqlite3_errmsg(db);
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return result;
}

TEST(ResultStore, SigkillKeepsEveryCommittedRowAndNoHalfRow) {
  TempDir dir;
  const fs::path file = dir.path() / ResultStore::kFileName;
  constexpr std::uint64_t kBatch = 100;
  constexpr std::uint64_t kKillAt = 1234;  // in the middle of a batch
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ResultStore store = ResultStore::create(file, test_meta());
    for (std::uint64_t trial = 0;; ++trial) {
      if (trial == kKillAt) raise(SIGKILL);
      store.insert(test_row(trial));
      if ((trial + 1) % kBatch == 0) store.commit();
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(WTERMSIG(status), SIGKILL);
  EXPECT_TRUE(fs::exists(fs::path(file.string() + "-wal")));  // recovery has work to do
  {
    const ResultStore store = ResultStore::open(file);
    EXPECT_EQ(store.row_count(), kKillAt / kBatch * kBatch);
    std::uint64_t expected = 0;
    store.for_each_row([&](const TrialRow& row) {
      const TrialRow want = test_row(expected++);
      EXPECT_EQ(row.trial, want.trial);
      EXPECT_EQ(row.object, want.object);
      EXPECT_EQ(row.metrics.peak_grip_N, want.metrics.peak_grip_N);
    });
  }
  EXPECT_EQ(integrity_check(file), "ok");
}

TEST(ResultStore, Throughput) {
  TempDir dir;
  constexpr std::uint64_t kRows = 100000;
  StoreMeta meta = test_meta();
  meta.trial_count = kRows;
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, meta);
  std::vector<TrialRow> rows;
  for (std::uint64_t i = 0; i < kRows; ++i) rows.push_back(test_row(i));

  auto start = std::chrono::steady_clock::now();
  for (const TrialRow& row : rows) {
    store.insert(row);
    if (store.uncommitted() == 1000) store.commit();
  }
  store.commit();
  const double insert_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  start = std::chrono::steady_clock::now();
  std::uint64_t read = 0;
  store.for_each_row([&](const TrialRow&) { ++read; });
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(read, kRows);

  // One commit per row: what a slow sweep (each trial committed alone) costs.
  constexpr std::uint64_t kSingle = 5000;
  start = std::chrono::steady_clock::now();
  for (std::uint64_t i = 0; i < kSingle; ++i) {
    TrialRow row = test_row(kRows + i);
    store.insert(row);
    store.commit();
  }
  const double single_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const double insert_rate = static_cast<double>(kRows) / insert_s;
  std::printf("[ perf     ] insert %llu rows, commit every 1000: %.0f rows/s\n",
              static_cast<unsigned long long>(kRows), insert_rate);
  std::printf("[ perf     ] read %llu rows in trial order: %.0f rows/s\n",
              static_cast<unsigned long long>(kRows), static_cast<double>(kRows) / read_s);
  std::printf("[ perf     ] insert + commit each row: %.0f rows/s\n",
              static_cast<double>(kSingle) / single_s);
  RecordProperty("insert_rows_per_s", std::to_string(static_cast<long long>(insert_rate)));
  EXPECT_GT(insert_rate, 10000.0);  // a physics trial takes far longer than 0.1 ms
}

}  // namespace
}  // namespace griplab::experiments
