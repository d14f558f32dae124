#include "experiments/mpi_runner.h"

#include "engine/input_error.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#ifdef GRIPLAB_HAVE_MPI
#include "experiments/trial_row_codec.h"

#include <fcntl.h>
#include <mpi.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <future>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>
#endif

namespace griplab::experiments {

std::uint64_t launcher_world_size(const std::function<const char*(const char*)>& getenv) {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* value = getenv(name);
    if (value == nullptr) continue;
    const std::string_view text(value);
    std::uint64_t size = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), size);
    if (error == std::errc() && end == text.data() + text.size()) return size;
  }
  return 0;
}

#ifdef GRIPLAB_HAVE_MPI
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kRequest = 1;  ///< worker -> 0: a result (or "ready"), asking for work
constexpr int kWork = 2;     ///< 0 -> worker: one trial index, or empty: stop

/// How long a rank sleeps between checks for a message it waits for. Blocking MPI calls spin
/// on a core (Open MPI polls), which would slow the trials of an oversubscribed node.
constexpr std::chrono::microseconds kPoll{500};
constexpr std::chrono::microseconds kNoWait{0};

/// 64-bit FNV-1a: a hash of the resolved experiment file, for the vote.
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

/// First byte of a kRequest message: what it carries.
enum class RequestKind : std::uint8_t {
  ready = 0,          ///< nothing to report (the worker's first request)
  row = 1,            ///< then: the TrialRow
  error = 2,          ///< then: the exception's what() (a std::exception)
  unknown_error = 3,  ///< the trial threw something that is not a std::exception
};

/// Thrown on rank 0 for a trial whose run() threw a non-std exception on a worker, so that
/// run_sweep records it exactly as it would a local one ("exception of unknown type").
struct RemoteUnknownException {};

/// Ends the whole job after an internal error (a broken message, a lost worker): the other
/// ranks cannot finish without this one. Committed rows stay in the store for --resume.
[[noreturn]] void abort_job(int rank, const char* what) {
  if (rank == 0) std::fprintf(stderr, "griplab: internal error (MPI rank 0): %s\n", what);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();  // MPI_Abort does not return
}

/// The status of a pending message from `source` with `tag`, or nothing.
std::optional<MPI_Status> probe(int source, int tag) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
  if (flag == 0) return std::nullopt;
  return status;
}

/// Waits (sleeping, not spinning) for a message from `source` with `tag`.
MPI_Status wait_for(int source, int tag) {
  for (;;) {
    if (std::optional<MPI_Status> status = probe(source, tag)) return *status;
    std::this_thread::sleep_for(kPoll);
  }
}

/// Receives the byte message that `status` (from probe or wait_for) announced.
std::vector<std::uint8_t> receive_bytes(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

void send_bytes(const std::vector<std::uint8_t>& bytes, int destination, int tag) {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::length_error("MPI message of " + std::to_string(bytes.size()) + " bytes");
  }
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag,
           MPI_COMM_WORLD);
}

/// A trial that run_sweep wants run, and where its row goes.
struct Job {
  std::uint64_t trial = 0;
  std::promise<TrialRow> row;
};

/// Trials on their way from run_sweep's threads to rank 0's main thread (the only one that
/// calls MPI). Closed when run_sweep has returned.
class Mailbox final {
 public:
  /// From a run_sweep thread: queues `trial` and blocks until its row arrives; rethrows the
  /// exception the trial threw on its worker.
  TrialRow run(std::uint64_t trial) {
    std::future<TrialRow> row;
    {
      const std::lock_guard lock(mutex_);
      jobs_.push_back(Job{trial, {}});
      row = jobs_.back().row.get_future();
    }
    changed_.notify_one();
    return row.get();
  }

  /// From the main thread: the oldest queued job, waiting up to `timeout` for one.
  std::optional<Job> pop(std::chrono::microseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return !jobs_.empty() || closed_; });
    if (jobs_.empty()) return std::nullopt;
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    return job;
  }

  void close() {
    {
      const std::lock_guard lock(mutex_);
      closed_ = true;
    }
    changed_.notify_all();
  }

  [[nodiscard]] bool closed() const {
    const std::lock_guard lock(mutex_);
    return closed_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  bool closed_ = false;
};

/// What run_sweep sees on rank 0: the experiment's own description, with run() done remotely.
class RemoteTrials final : public TrialSource {
 public:
  RemoteTrials(const TrialSource& local, Mailbox& mailbox) : local_(local), mailbox_(mailbox) {}

  [[nodiscard]] std::string name() const override { return local_.name(); }
  [[nodiscard]] std::uint64_t trial_count() const override { return local_.trial_count(); }
  [[nodiscard]] std::uint64_t master_seed() const override { return local_.master_seed(); }
  [[nodiscard]] std::vector<std::string> parameter_keys() const override {
    return local_.parameter_keys();
  }
  [[nodiscard]] std::vector<std::string> swept_keys() const override {
    return local_.swept_keys();
  }
  [[nodiscard]] std::vector<std::string> measure_keys() const override {
    return local_.measure_keys();
  }
  [[nodiscard]] TrialRow run(std::uint64_t trial) const override { return mailbox_.run(trial); }

 private:
  const TrialSource& local_;
  Mailbox& mailbox_;
};

/// Rank 0's view of one worker.
struct WorkerSlot {
  bool waiting = false;    ///< its last request is unanswered: it is idle
  std::optional<Job> job;  ///< the trial it is running
};

/// Rank 0's main thread: passes jobs to idle workers and their replies back to run_sweep.
class Dispatcher final {
 public:
  explicit Dispatcher(int size) : slots_(static_cast<std::size_t>(size)) {}

  /// Serves until the mailbox is closed (run_sweep has returned, so no job is in flight).
  void serve(Mailbox& mailbox) {
    while (!mailbox.closed()) {
      bool received = false;
      while (const std::optional<MPI_Status> status = probe(MPI_ANY_SOURCE, kRequest)) {
        take_request(*status);
        received = true;
      }
      const int idle = idle_worker();
      if (idle == 0) {
        if (!received) std::this_thread::sleep_for(kPoll);
      } else if (std::optional<Job> job = mailbox.pop(received ? kNoWait : kPoll)) {
        send_job(idle, std::move(*job));
      }
    }
  }

  /// Answers every worker's last request with stop (waiting for the first request of a
  /// worker that has not sent it yet).
  void release() {
    for (int rank = 1; rank < static_cast<int>(slots_.size()); ++rank) {
      if (slot(rank).job) throw std::logic_error("worker " + std::to_string(rank) + " still busy");
      if (!slot(rank).waiting) take_request(wait_for(rank, kRequest));
      MPI_Send(nullptr, 0, MPI_UINT64_T, rank, kWork, MPI_COMM_WORLD);
      slot(rank).waiting = false;
    }
  }

 private:
  WorkerSlot& slot(int rank) { return slots_[static_cast<std::size_t>(rank)]; }

  /// The rank of a worker waiting for work, or 0 if none is.
  int idle_worker() {
    for (int rank = 1; rank < static_cast<int>(slots_.size()); ++rank) {
      if (slot(rank).waiting) return rank;
    }
    return 0;
  }

  void send_job(int rank, Job job) {
    const std::uint64_t trial = job.trial;
    slot(rank).job = std::move(job);
    slot(rank).waiting = false;
    MPI_Send(&trial, 1, MPI_UINT64_T, rank, kWork, MPI_COMM_WORLD);
  }

  /// Receives a request and hands the result it carries to the run_sweep thread waiting.
  void take_request(const MPI_Status& status) {
    const std::vector<std::uint8_t> bytes = receive_bytes(status);
    WorkerSlot& worker = slot(status.MPI_SOURCE);
    ByteReader in(bytes);
    const auto kind = static_cast<RequestKind>(in.u8());
    if ((kind == RequestKind::ready) == worker.job.has_value() || worker.waiting) {
      throw std::logic_error("unexpected request from worker " + std::to_string(status.MPI_SOURCE));
    }
    switch (kind) {
      case RequestKind::ready:
        in.expect_end();
        break;
      case RequestKind::row: {
        TrialRow row = decode_trial_row(in);
        in.expect_end();
        worker.job->row.set_value(std::move(row));
        break;
      }
      case RequestKind::error: {
        std::runtime_error error(in.text());
        in.expect_end();
        worker.job->row.set_exception(std::make_exception_ptr(std::move(error)));
        break;
      }
      case RequestKind::unknown_error:
        in.expect_end();
        worker.job->row.set_exception(std::make_exception_ptr(RemoteUnknownException{}));
        break;
      default:
        throw std::logic_error("bad request kind from worker " + std::to_string(status.MPI_SOURCE));
    }
    worker.job.reset();
    worker.waiting = true;
  }

  std::vector<WorkerSlot> slots_;  ///< by rank; slot 0 (rank 0 itself) unused
};

/// A worker's request that carries the result of running `trial`.
std::vector<std::uint8_t> run_trial(const TrialSource& source, std::uint64_t trial) {
  ByteWriter out;
  try {
    TrialRow row = source.run(trial);
    out.u8(static_cast<std::uint8_t>(RequestKind::row));
    encode_trial_row(row, out);
  } catch (const std::exception& error) {
    out = ByteWriter();
    out.u8(static_cast<std::uint8_t>(RequestKind::error));
    out.text(error.what());
  } catch (...) {
    out = ByteWriter();
    out.u8(static_cast<std::uint8_t>(RequestKind::unknown_error));
  }
  return out.take();
}

/// Sends this process's stdout and stderr to /dev/null.
void silence_output() {
  std::fflush(stdout);
  std::fflush(stderr);
  const int null = open("/dev/null", O_WRONLY);
  if (null < 0) return;
  dup2(null, STDOUT_FILENO);
  dup2(null, STDERR_FILENO);
  close(null);
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (launcher_world_size(std::getenv) <= 1) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (rank_ != 0) silence_output();
  if (provided < MPI_THREAD_FUNNELED) abort_job(rank_, "MPI does not provide MPI_THREAD_FUNNELED");
}

MpiSession::~MpiSession() {
  if (!active()) return;
  if (stage_ == Stage::before_vote) (void)vote(false, 0);
  if (stage_ == Stage::running) abort_job(rank_, "a rank left in the middle of the run");
  MPI_Finalize();
}

MpiSession::Vote MpiSession::vote(bool loaded, std::uint64_t experiment_hash) {
  // min(hash) == hash and min(~hash) == ~hash on every rank iff every hash is the same.
  const std::uint64_t mine[3] = {loaded ? 1u : 0u, experiment_hash, ~experiment_hash};
  std::uint64_t all[3] = {};
  MPI_Allreduce(mine, all, 3, MPI_UINT64_T, MPI_MIN, MPI_COMM_WORLD);
  Vote result = Vote::all_ready;
  if (all[0] == 0) {
    result = Vote::someone_failed;
  } else if (all[1] != mine[1] || all[2] != mine[2]) {
    result = Vote::experiments_differ;
  }
  stage_ = result == Vote::all_ready ? Stage::running : Stage::done;
  return result;
}

RunSummary MpiSession::run_sweep(const TrialSource& source, const RunOptions& options) {
  if (!active() || rank_ != 0) throw std::logic_error("MpiSession::run_sweep: not MPI rank 0");
  switch (vote(true, fnv1a(options.experiment_text))) {
    case Vote::all_ready:
      break;
    case Vote::someone_failed:
      throw InputError("mpirun: another rank could not start the run (run the same command "
                       "without mpirun to see its error)");
    case Vote::experiments_differ:
      throw InputError("mpirun: the ranks resolved different experiments (do all nodes see the "
                       "same experiment and object files?)");
  }

  Mailbox mailbox;
  const RemoteTrials remote(source, mailbox);
  RunOptions remote_options = options;
  remote_options.jobs = static_cast<unsigned>(size_ - 1);  // one trial in flight per worker
  std::optional<RunSummary> summary;
  std::exception_ptr error;
  std::thread sweep([&] {
    try {
      summary = experiments::run_sweep(remote, remote_options);
    } catch (...) {
      error = std::current_exception();
    }
    mailbox.close();
  });
  try {
    Dispatcher dispatcher(size_);
    dispatcher.serve(mailbox);
    sweep.join();
    dispatcher.release();
  } catch (const std::exception& failure) {
    abort_job(rank_, failure.what());  // the sweep thread is blocked on a reply: end the job
  }
  stage_ = Stage::done;
  if (error) std::rethrow_exception(error);
  return *summary;
}

int MpiSession::serve_trials(const TrialSource& source, const RunOptions& options) {
  if (!is_worker()) throw std::logic_error("MpiSession::serve_trials: not an MPI worker");
  if (vote(true, fnv1a(options.experiment_text)) != Vote::all_ready) return 2;
  std::vector<std::uint8_t> request = {static_cast<std::uint8_t>(RequestKind::ready)};
  for (;;) {
    send_bytes(request, 0, kRequest);
    const MPI_Status status = wait_for(0, kWork);
    int count = 0;
    MPI_Get_count(&status, MPI_UINT64_T, &count);
    std::uint64_t trial = 0;
    MPI_Recv(&trial, count, MPI_UINT64_T, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (count == 0) break;
    request = run_trial(source, trial);
  }
  stage_ = Stage::done;
  return 0;
}

#else  // built without MPI: every session is inactive

MpiSession::MpiSession(int& /*argc*/, char**& /*argv*/) {
  const std::uint64_t size = launcher_world_size(std::getenv);
  if (size > 1) {
    std::fprintf(stderr,
                 "griplab: error: started by an MPI launcher with %llu ranks, but this griplab "
                 "was built without MPI (install libopenmpi-dev and rebuild, or run it without "
                 "mpirun)\n",
                 static_cast<unsigned long long>(size));
    std::exit(2);
  }
}

MpiSession::~MpiSession() = default;

MpiSession::Vote MpiSession::vote(bool /*loaded*/, std::uint64_t /*experiment_hash*/) {
  return Vote::someone_failed;
}

RunSummary MpiSession::run_sweep(const TrialSource& /*source*/, const RunOptions& /*options*/) {
  throw std::logic_error("MpiSession::run_sweep: griplab was built without MPI");
}

int MpiSession::serve_trials(const TrialSource& /*source*/, const RunOptions& /*options*/) {
  throw std::logic_error("MpiSession::serve_trials: griplab was built without MPI");
}

#endif

}  // namespace griplab::experiments
