#pragma once
// The crash-safe result store of a run: `results.sqlite` in the run directory (SPEC §6).
//
// Tables
//   meta(key TEXT PRIMARY KEY, value TEXT)  - what experiment this is (see StoreMeta); written
//                                             once when the store is created
//   trials(trial INTEGER PRIMARY KEY, ...)  - one row per finished trial: every TrialRow field,
//                                             then one column p0, p1, ... per parameter key
//                                             (a number or a text, SQLite's dynamic typing)
//
// Crash safety: SQLite in WAL mode with synchronous=NORMAL. A transaction is durable once
// commit() returns as far as the process is concerned (a SIGKILL loses nothing committed; a
// power cut may lose the last commits but never corrupts the file), and a row is either wholly
// in the store or not at all. Rows inserted since the last commit() are lost on a kill.
//
// Exclusive use: the store holds an exclusive lock for as long as it is open (SQLite's
// EXCLUSIVE locking mode, which also lets WAL mode work without shared memory, e.g. on network
// file systems), so a second process opening the same run directory gets a clear error instead
// of corrupting it. A ResultStore is not thread-safe; one thread uses it at a time.
//
// Numbers are stored as 8-byte IEEE doubles and read back bit for bit, except that NaN is
// stored as NULL (SQLite has no NaN) and reads back as a quiet NaN.

#include "experiments/trial_row.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace griplab::experiments {

/// Group of a trial whose run() threw before producing a row: its group, seed, object, policy
/// and parameters are unknown, stored as NULL and read back as this group, seed 0, empty texts
/// and NaN parameters. Report writers leave those fields empty.
inline constexpr std::uint64_t kUnknownGroup = std::numeric_limits<std::uint64_t>::max();

/// Thrown by ResultStore::insert for a trial index the store already holds.
class DuplicateTrialError final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a store holds: identifies the experiment so that --resume and merge can check that they
/// are continuing the same one.
struct StoreMeta {
  std::string experiment;                   ///< TrialSource::name()
  std::uint64_t master_seed = 0;
  std::uint64_t trial_count = 0;            ///< trials in the whole experiment (all shards)
  std::vector<std::string> parameter_keys;  ///< dotted names, in TrialRow::parameters order
  std::vector<std::string> swept_keys;      ///< the subset that defines a group
  std::vector<std::string> measure_keys;    ///< TrialMetrics::measures names (columns m0, m1, ...)
  std::string experiment_text;              ///< the resolved experiment file
  std::uint64_t shard_index = 0;            ///< this store holds trials with index % count == index
  std::uint64_t shard_count = 1;
};

/// Describes how `stored` and `wanted` differ as experiments, one "field: stored X, wanted Y"
/// clause per differing field joined by "; " (long texts are not quoted, only named).
/// Empty when they are the same experiment. The shard fields are not compared.
[[nodiscard]] std::string experiment_mismatch(const StoreMeta& stored, const StoreMeta& wanted);

class ResultStore final {
 public:
  /// The store's file name inside a run directory.
  static constexpr std::string_view kFileName = "results.sqlite";

  /// Creates a new, empty store at `file` (which must not exist) holding `meta`.
  /// Throws griplab::InputError if the file exists or cannot be created, naming the file.
  [[nodiscard]] static ResultStore create(const std::filesystem::path& file, const StoreMeta& meta);

  /// Opens an existing store. Throws griplab::InputError, naming the file, if it does not exist,
  /// is not a griplab result store, or is in use by another process.
  [[nodiscard]] static ResultStore open(const std::filesystem::path& file);

  ResultStore(ResultStore&&) noexcept;
  ResultStore& operator=(ResultStore&&) noexcept;
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;
  /// Commits any uncommitted rows (they are whole rows) and closes the file.
  ~ResultStore();

  [[nodiscard]] const StoreMeta& meta() const;
  [[nodiscard]] const std::filesystem::path& file() const;

  /// Adds one finished trial inside the current transaction (opened on demand).
  /// Throws std::invalid_argument if the row's parameter keys are not meta().parameter_keys
  /// (allowed to be empty for a kUnknownGroup row), DuplicateTrialError if the trial is
  /// already stored, std::runtime_error if SQLite fails.
  void insert(const TrialRow& row);

  /// Makes every row inserted so far durable (no-op when nothing is pending).
  void commit();

  /// Rows inserted since the last commit().
  [[nodiscard]] std::size_t uncommitted() const;

  /// Number of stored trials.
  [[nodiscard]] std::uint64_t row_count() const;

  /// Indices of the stored trials, ascending (8 bytes per trial; see for_each_finished_trial).
  [[nodiscard]] std::vector<std::uint64_t> finished_trials() const;

  /// Calls `visit(trial)` for every stored trial index, ascending, without holding them.
  void for_each_finished_trial(const std::function<void(std::uint64_t)>& visit) const;

  /// Calls `visit(row)` for every stored row in trial order. Rows are streamed from the file
  /// (memory does not grow with the number of trials); the reference is valid during the call.
  void for_each_row(const std::function<void(const TrialRow&)>& visit) const;

 private:
  struct Impl;
  explicit ResultStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace griplab::experiments
