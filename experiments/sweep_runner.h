#pragma once
// Runs the trials of an experiment on a pool of threads into a run directory, and merges the
// run directories of shards (SPEC §6: `griplab run` and `griplab merge`).
//
// Run directory: results.sqlite (the crash-safe store), trials.csv, summary.json, summary.md
// and plots/ (see report_writers.h and plots.h); the reports are rewritten from the store at
// the end of every run, merge or interrupted run.
//
// Determinism: the store and the reports depend only on which trials are finished, never on
// the number of threads or the order in which they finish (TrialSource::run is a pure function
// of the trial index); wall_s is the only column that differs between identical runs.
//
// Threads: worker threads take trial indices one at a time from a shared counter (dynamic
// hand-out) and push finished rows into a bounded queue; the calling thread is the only writer
// of the store and commits whatever has accumulated after each batch it drains, so a kill loses
// at most the trials in flight and the rows of the batch being written.

#include "experiments/trial_source.h"

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace griplab::experiments {

struct RunOptions {
  std::filesystem::path out_dir;   ///< the run directory; created if it does not exist
  unsigned jobs = 0;               ///< worker threads; 0 = one per hardware thread
  std::uint64_t shard_index = 0;   ///< run the trials with index % shard_count == shard_index
  std::uint64_t shard_count = 1;
  bool resume = false;             ///< continue the run in out_dir, skipping finished trials
  bool quiet = false;              ///< no progress bar and no notes on stderr
  /// The resolved experiment file (after --set overrides): stored in the run's meta, so that
  /// --resume can check it is the same experiment, and echoed in every report's context.
  std::string experiment_text;
  /// Set to true (e.g. by the CLI's SIGINT handler, which should do nothing else) to stop:
  /// no new trials are started, the ones in flight are finished and recorded, the reports are
  /// written and the summary says `interrupted`. Must outlive the call; may be null.
  /// Example handler: `static std::atomic<bool> stop; void on_sigint(int) { stop = true; }`.
  const std::atomic<bool>* interrupt = nullptr;
};

struct RunSummary {
  std::filesystem::path out_dir;
  std::uint64_t trial_count = 0;   ///< trials in the experiment (all shards)
  std::uint64_t shard_trials = 0;  ///< trials this run is responsible for (its shard)
  std::uint64_t finished = 0;      ///< of shard_trials, how many the store now holds
  std::uint64_t resumed = 0;       ///< of finished, how many an earlier run had recorded
  std::uint64_t invalid = 0;       ///< trials run by this call that were recorded invalid
  std::uint64_t threw = 0;         ///< of `invalid`, those whose run() threw (reason = its text)
  bool interrupted = false;        ///< stopped by RunOptions::interrupt before finishing
  double wall_s = 0.0;             ///< wall-clock time of the call
  std::string note;                ///< a one-line remark for the user (e.g. gnuplot missing)

  /// 130 (the shell's code for SIGINT) if interrupted, else 0.
  [[nodiscard]] int exit_code() const { return interrupted ? 130 : 0; }
};

/// Runs every trial of `source` in the options' shard that the run directory does not hold yet,
/// records each in the store as it finishes, then writes the reports.
///
/// A trial whose run() throws is recorded as invalid, in no group (kUnknownGroup), with the
/// exception's text as invalid_reason; the sweep goes on. Each row's wall_s is measured here.
///
/// Throws griplab::InputError (one line, naming the directory and what to do) if out_dir
/// cannot be created or written, if it already holds a store and resume is false, if resume
/// is true and the store holds a different experiment or shard, or if the shard is malformed.
/// With resume and no store yet, the run simply starts.
RunSummary run_sweep(const TrialSource& source, const RunOptions& options);

/// Combines the stores of `shard_dirs` (shards of one experiment, from run_sweep) into a new
/// store in `out_dir` and writes its reports; its trials.csv equals that of an unsharded run
/// except for wall_s. The merged store is shard 0/1, so `--resume` on it runs missing trials.
///
/// Throws griplab::InputError if no shard is given, a shard has no store, the shards hold
/// different experiments, two of them are the same shard or hold the same trial, or out_dir
/// already holds a store. On error no store is left in out_dir.
RunSummary merge_runs(const std::filesystem::path& out_dir,
                      const std::vector<std::filesystem::path>& shard_dirs, bool quiet = false);

}  // namespace griplab::experiments
