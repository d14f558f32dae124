#include "experiments/sweep_runner.h"

#include "engine/input_error.h"
#include "experiments/plots.h"
#include "experiments/report_writers.h"
#include "experiments/result_store.h"
#include "experiments/run_context.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <string_view>
#include <thread>
#include <utility>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Finished rows on their way from the workers to the writer. Bounded, so that fast trials
/// cannot outrun the store and grow memory.
class RowQueue final {
 public:
  RowQueue(std::size_t capacity, unsigned producers) : capacity_(capacity), producers_(producers) {}

  /// Blocks while the queue is full. Returns false (dropping the row) once aborted.
  bool push(TrialRow&& row) {
    std::unique_lock lock(mutex_);
    not_full_.wait(lock, [&] { return aborted_ || rows_.size() < capacity_; });
    if (aborted_) return false;
    rows_.push_back(std::move(row));
    not_empty_.notify_one();
    return true;
  }

  /// Called by each producer when it has no more rows.
  void producer_done() {
    const std::lock_guard lock(mutex_);
    --producers_;
    not_empty_.notify_one();
  }

  /// Wakes everyone and makes push() fail (the writer has given up).
  void abort() {
    const std::lock_guard lock(mutex_);
    aborted_ = true;
    not_full_.notify_all();
    not_empty_.notify_all();
  }

  /// Waits up to `timeout` for rows, then moves all queued rows into `out` (cleared first).
  /// Returns false when every producer is done and nothing is left.
  bool pop_all(std::vector<TrialRow>& out, std::chrono::milliseconds timeout) {
    out.clear();
    std::unique_lock lock(mutex_);
    not_empty_.wait_for(lock, timeout, [&] { return !rows_.empty() || producers_ == 0; });
    while (!rows_.empty()) {
      out.push_back(std::move(rows_.front()));
      rows_.pop_front();
    }
    not_full_.notify_all();
    return !out.empty() || producers_ > 0;
  }

 private:
  std::mutex mutex_;
  std::condition_variable not_empty_;
  std::condition_variable not_full_;
  std::deque<TrialRow> rows_;
  std::size_t capacity_;
  unsigned producers_;
  bool aborted_ = false;
};

/// done/total, trials/s and ETA on stderr unless quiet: on a terminal one line redrawn at
/// most 5 times a second; otherwise (a batch log) a new line every 10 s.
class ProgressBar final {
 public:
  ProgressBar(std::uint64_t total, bool quiet)
      : enabled_(!quiet && total > 0), terminal_(isatty(STDERR_FILENO) == 1), total_(total) {}

  void update(std::uint64_t done, bool force = false) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    const auto period = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
    if (!force && now - last_draw_ < period) return;
    if (!terminal_ && !force && last_draw_ == Clock::time_point{}) {
      last_draw_ = now;  // the first log line after one period, not at the start
      return;
    }
    last_draw_ = now;
    const double elapsed = seconds_since(start_);
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    const double fraction = static_cast<double>(done) / static_cast<double>(total_);
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::string eta = "--:--:--";
    if (rate > 0.0) {
      const auto s = static_cast<long long>(static_cast<double>(total_ - done) / rate);
      std::array<char, 32> text{};
      std::snprintf(text.data(), text.size(), "%02lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
      eta = text.data();
    }
    std::fprintf(stderr, "%s[%s] %llu/%llu %5.1f%%  %.1f trials/s  ETA %s%s",
                 terminal_ ? "\r" : "griplab: ", bar.c_str(),
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
                 100.0 * fraction, rate, eta.c_str(), terminal_ ? " " : "\n");
    std::fflush(stderr);
    drawn_ = true;
  }

  void finish(std::uint64_t done) {
    if (!terminal_ && !drawn_) return;  // a short batch run: the summary line says it all
    update(done, /*force=*/true);
    if (drawn_ && terminal_) std::fputc('\n', stderr);
  }

 private:
  bool enabled_;
  bool terminal_;
  std::uint64_t total_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_draw_{};
  bool drawn_ = false;
};

/// Joins every thread on scope exit, so that an exception cannot leave one running.
class JoinAll final {
 public:
  explicit JoinAll(std::vector<std::thread>& threads) : threads_(threads) {}
  JoinAll(const JoinAll&) = delete;
  JoinAll& operator=(const JoinAll&) = delete;
  ~JoinAll() {
    for (std::thread& t : threads_) {
      if (t.joinable()) t.join();
    }
  }

 private:
  std::vector<std::thread>& threads_;
};

/// The row recorded for a trial whose run() failed to produce a usable one.
TrialRow invalid_row(std::uint64_t trial, std::string reason) {
  TrialRow row;
  row.trial = trial;
  row.group = kUnknownGroup;
  row.outcome = engine::Outcome::invalid;
  row.metrics.invalid_reason = std::move(reason);
  return row;
}

/// Runs one trial, turning an exception or a malformed row into an invalid row.
TrialRow run_one(const TrialSource& source, std::uint64_t trial,
                 const std::vector<std::string>& keys) {
  const Clock::time_point start = Clock::now();
  TrialRow row;
  try {
    row = source.run(trial);
    bool keys_match = row.parameters.size() == keys.size();
    for (std::size_t i = 0; keys_match && i < keys.size(); ++i) {
      keys_match = row.parameters[i].key == keys[i];
    }
    if (row.trial != trial) {
      row = invalid_row(trial, "run(" + std::to_string(trial) + ") returned trial " +
                                   std::to_string(row.trial));
    } else if (!keys_match) {
      row = invalid_row(trial, "run(" + std::to_string(trial) +
                                   ") returned parameters other than parameter_keys()");
    } else if (row.group == kUnknownGroup) {
      row = invalid_row(trial, "run(" + std::to_string(trial) + ") returned a reserved group index");
    }
  } catch (const std::exception& error) {
    row = invalid_row(trial, std::string("exception: ") + error.what());
  } catch (...) {
    row = invalid_row(trial, "exception of unknown type");
  }
  row.wall_s = seconds_since(start);
  return row;
}

/// Creates `dir` if needed and checks that files can be created in it.
void prepare_directory(const fs::path& dir, std::string_view flag) {
  const std::string name = std::string(flag) + " " + dir.string();
  if (dir.empty()) throw InputError(std::string(flag) + ": no directory given");
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw InputError(name + ": cannot create the directory: " + error.message());
  if (!fs::is_directory(dir, error)) throw InputError(name + ": not a directory");
  if (access(dir.c_str(), W_OK | X_OK) != 0) {
    throw InputError(name + ": the directory is not writable");
  }
}

/// Writes trials.csv, summary.json, summary.md and plots/ from the store; returns the note of
/// the plots (empty if all were rendered).
std::string write_reports(const ResultStore& store, const fs::path& out_dir) {
  const RunContext context = make_run_context(store.meta().master_seed, store.meta().experiment_text);
  write_trials_csv(store, out_dir / "trials.csv");
  const SweepSummary summary = summarize(store);
  write_summary_json(summary, context, out_dir / "summary.json");
  write_summary_markdown(summary, context, out_dir / "summary.md");
  return write_plots(summary, context, out_dir / "plots").note;
}

void print_note(const std::string& note, bool quiet) {
  if (!note.empty() && !quiet) std::fprintf(stderr, "griplab: %s\n", note.c_str());
}

StoreMeta meta_of(const TrialSource& source, const RunOptions& options) {
  StoreMeta meta;
  meta.experiment = source.name();
  meta.master_seed = source.master_seed();
  meta.trial_count = source.trial_count();
  meta.parameter_keys = source.parameter_keys();
  meta.swept_keys = source.swept_keys();
  meta.measure_keys = source.measure_keys();
  meta.experiment_text = options.experiment_text;
  meta.shard_index = options.shard_index;
  meta.shard_count = options.shard_count;
  return meta;
}

std::string shard_text(std::uint64_t index, std::uint64_t count) {
  return std::to_string(index) + "/" + std::to_string(count);
}

/// Opens (with resume) or creates the run's store, refusing to mix experiments or runs.
ResultStore open_run_store(const fs::path& file, const StoreMeta& wanted, bool resume) {
  std::error_code error;
  const bool exists = fs::exists(file, error);
  if (exists && !resume) {
    throw InputError("--out " + file.parent_path().string() + " already holds a run (" +
                     file.filename().string() +
                     "); pass --resume to continue it or choose another --out");
  }
  if (!exists) return ResultStore::create(file, wanted);
  ResultStore store = ResultStore::open(file);
  const StoreMeta& stored = store.meta();
  std::string mismatch = experiment_mismatch(stored, wanted);
  if (stored.shard_index != wanted.shard_index || stored.shard_count != wanted.shard_count) {
    if (!mismatch.empty()) mismatch += "; ";
    mismatch += "shard: stored " + shard_text(stored.shard_index, stored.shard_count) +
                ", wanted " + shard_text(wanted.shard_index, wanted.shard_count);
  }
  if (!mismatch.empty()) {
    throw InputError("--resume: " + file.string() + " holds a different run (" + mismatch +
                     "); resume with the same experiment, --seed, --trials, --set and --shard, "
                     "or choose another --out");
  }
  return store;
}

/// Number of trial indices t < count with t % shard_count == shard_index.
std::uint64_t trials_in_shard(std::uint64_t count, std::uint64_t index, std::uint64_t shards) {
  return count > index ? (count - index - 1) / shards + 1 : 0;
}

}  // namespace

RunSummary run_sweep(const TrialSource& source, const RunOptions& options) {
  const Clock::time_point start = Clock::now();
  if (options.shard_count == 0 || options.shard_index >= options.shard_count) {
    throw InputError("--shard " + shard_text(options.shard_index, options.shard_count) +
                     ": expected I/N with 0 <= I < N");
  }
  prepare_directory(options.out_dir, "--out");
  const StoreMeta wanted = meta_of(source, options);
  ResultStore store =
      open_run_store(options.out_dir / ResultStore::kFileName, wanted, options.resume);

  RunSummary summary;
  summary.out_dir = options.out_dir;
  summary.trial_count = wanted.trial_count;
  summary.shard_trials = trials_in_shard(wanted.trial_count, options.shard_index, options.shard_count);

  // Trials an earlier run finished, sorted: memory grows with what the store holds, not with
  // the experiment's trial count.
  std::vector<std::uint64_t> finished;
  store.for_each_finished_trial([&](std::uint64_t trial) {
    if (trial < wanted.trial_count && trial % options.shard_count == options.shard_index) {
      finished.push_back(trial);
    }
  });
  std::sort(finished.begin(), finished.end());
  finished.erase(std::unique(finished.begin(), finished.end()), finished.end());
  summary.resumed = finished.size();
  const auto done = [&](std::uint64_t trial) {
    return std::binary_search(finished.begin(), finished.end(), trial);
  };
  summary.finished = summary.resumed;
  const std::uint64_t to_run = summary.shard_trials - summary.resumed;

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned jobs = options.jobs == 0 ? cores : options.jobs;
  const auto workers = static_cast<unsigned>(std::min<std::uint64_t>(jobs, to_run));

  const auto stop_requested = [&] {
    return options.interrupt != nullptr && options.interrupt->load(std::memory_order_relaxed);
  };
  const std::uint64_t positions = summary.shard_trials;
  std::atomic<std::uint64_t> next_position{0};  // position p is trial shard_index + p * shard_count
  RowQueue queue(std::max<std::size_t>(256, 64 * std::size_t{workers}), workers);
  const std::vector<std::string>& keys = wanted.parameter_keys;
  const auto work = [&] {
    while (!stop_requested()) {
      const std::uint64_t position = next_position.fetch_add(1);
      const std::uint64_t trial = options.shard_index + position * options.shard_count;
      if (position >= positions) break;
      if (done(trial)) continue;
      if (!queue.push(run_one(source, trial, keys))) break;
    }
    queue.producer_done();
  };

  ProgressBar progress(to_run, options.quiet);
  std::uint64_t ran = 0;
  {
    std::vector<std::thread> threads;
    const JoinAll join(threads);
    try {
      for (unsigned i = 0; i < workers; ++i) threads.emplace_back(work);
      std::vector<TrialRow> batch;
      while (queue.pop_all(batch, std::chrono::milliseconds(200))) {
        for (const TrialRow& row : batch) {
          store.insert(row);
          if (row.outcome == engine::Outcome::invalid) ++summary.invalid;
          if (row.group == kUnknownGroup) ++summary.threw;
        }
        store.commit();  // group commit: everything that arrived while the last one ran
        ran += batch.size();
        progress.update(ran);
      }
    } catch (...) {
      queue.abort();  // unblock the workers; JoinAll waits for them
      throw;
    }
  }
  store.commit();
  progress.finish(ran);
  summary.finished += ran;
  summary.interrupted = stop_requested() && summary.finished < summary.shard_trials;

  summary.note = write_reports(store, options.out_dir);
  print_note(summary.note, options.quiet);
  summary.wall_s = seconds_since(start);
  return summary;
}

RunSummary merge_runs(const fs::path& out_dir, const std::vector<fs::path>& shard_dirs, bool quiet) {
  const Clock::time_point start = Clock::now();
  if (shard_dirs.empty()) throw InputError("merge: no shard directories given");

  // Pass 1: every shard is a store of the same experiment, and no shard is given twice.
  StoreMeta first;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> shards;
  for (std::size_t i = 0; i < shard_dirs.size(); ++i) {
    const StoreMeta meta = ResultStore::open(shard_dirs[i] / ResultStore::kFileName).meta();
    if (i == 0) first = meta;
    const std::string mismatch = experiment_mismatch(first, meta);
    if (!mismatch.empty()) {
      throw InputError("merge: " + shard_dirs[i].string() + " holds a different experiment than " +
                       shard_dirs[0].string() + " (" + mismatch + ")");
    }
    for (std::size_t j = 0; j < shards.size(); ++j) {
      if (shards[j] == std::pair{meta.shard_index, meta.shard_count}) {
        throw InputError("merge: " + shard_dirs[j].string() + " and " + shard_dirs[i].string() +
                         " are both shard " + shard_text(meta.shard_index, meta.shard_count));
      }
    }
    shards.emplace_back(meta.shard_index, meta.shard_count);
  }

  prepare_directory(out_dir, "merge");
  const fs::path file = out_dir / ResultStore::kFileName;
  if (fs::exists(file)) {
    throw InputError("merge: " + out_dir.string() + " already holds a run (" +
                     file.filename().string() + "); choose a new output directory");
  }
  StoreMeta merged_meta = first;
  merged_meta.shard_index = 0;
  merged_meta.shard_count = 1;

  RunSummary summary;
  summary.out_dir = out_dir;
  summary.trial_count = merged_meta.trial_count;
  summary.shard_trials = merged_meta.trial_count;
  try {
    ResultStore merged = ResultStore::create(file, merged_meta);
    // Pass 2: copy the rows, one shard at a time; a trial stored twice is an error.
    for (const fs::path& dir : shard_dirs) {
      const ResultStore shard = ResultStore::open(dir / ResultStore::kFileName);
      shard.for_each_row([&](const TrialRow& row) {
        try {
          merged.insert(row);
        } catch (const DuplicateTrialError&) {
          throw InputError("merge: trial " + std::to_string(row.trial) + " of " + dir.string() +
                           " is also in an earlier shard; the shards are not disjoint");
        }
        if (merged.uncommitted() >= 10000) merged.commit();
      });
    }
    merged.commit();
    summary.finished = merged.row_count();
    summary.note = write_reports(merged, out_dir);
  } catch (...) {
    // Leave no partial store behind, so that the merge can simply be run again.
    std::error_code ignored;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
      fs::remove(fs::path(file.string() + suffix), ignored);
    }
    throw;
  }
  print_note(summary.note, quiet);
  summary.wall_s = seconds_since(start);
  return summary;
}

}  // namespace griplab::experiments
