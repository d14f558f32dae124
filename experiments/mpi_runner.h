#pragma once
// One sweep on the processes of an MPI job: `mpirun -n K griplab run EXPERIMENT ...`.
//
// Roles. Rank 0 coordinates: it calls run_sweep (sweep_runner.h) exactly as a single process
// would, so it opens or resumes the store, decides from the store and --shard which trials are
// pending, records every row, honours SIGINT and writes every report; only the TrialSource it
// passes hands each trial to a worker instead of running it. Ranks 1..K-1 are workers: they
// build the same experiment from the same command line, run the trials rank 0 sends, one at a
// time, and send the rows back. Workers write no file and print nothing (their stdout and
// stderr are /dev/null from the start). Hence the outputs are a single-process run's:
// trials.csv is byte-identical except wall_s (measured by rank 0, so it includes the message
// round trip), and --resume, --shard and `griplab merge` work unchanged. --jobs is ignored:
// K-1 trials run at once, and rank 0 itself uses almost no CPU.
//
// Protocol (MPI_COMM_WORLD, point to point between rank 0 and each worker):
//   1. Every rank votes once (MPI_Allreduce): did it load the experiment, and a hash of the
//      resolved experiment file. Any failure or difference stops every rank before anything
//      is written; rank 0 reports it.
//   2. worker -> 0, tag kRequest: "ready", or the result of its last trial (a TrialRow, see
//      trial_row_codec.h, or the text of the exception the trial threw). Either asks for work.
//   3. 0 -> worker, tag kWork: one trial index (uint64), or an empty message: stop.
// Rank 0 answers a request as soon as run_sweep wants another trial run, and answers each
// worker's last request with stop once run_sweep has returned (finished, interrupted or
// failed), so every worker ends with it.
//
// Threads: only a rank's main thread calls MPI (MPI_THREAD_FUNNELED). On rank 0, run_sweep
// runs on a second thread while the main thread passes the messages.

#include "experiments/sweep_runner.h"
#include "experiments/trial_source.h"

#include <cstdint>
#include <functional>

namespace griplab::experiments {

/// Number of ranks an MPI launcher announced in the environment, or 0 if there is none:
/// OMPI_COMM_WORLD_SIZE (Open MPI's mpirun) or PMI_SIZE (MPICH's and Intel MPI's hydra, Slurm's
/// srun --mpi=pmi2). An unparsable value counts as none. `getenv` is std::getenv except in tests.
[[nodiscard]] std::uint64_t launcher_world_size(
    const std::function<const char*(const char*)>& getenv);

/// This process's part in an MPI job. MPI is initialized only when launcher_world_size() > 1;
/// otherwise the session is inactive and makes no MPI call, so a plain `griplab` (or
/// `mpirun -n 1 griplab`) never needs MPI.
class MpiSession final {
 public:
  /// Initializes MPI when an MPI launcher started this process with more than one rank, and
  /// sends a worker's stdout and stderr to /dev/null. A griplab built without MPI and started
  /// that way prints an error and exits with code 2 (each rank would run the whole sweep).
  MpiSession(int& argc, char**& argv);

  /// Finalizes MPI. A rank that never called run_sweep or serve_trials (it failed to load the
  /// experiment, or ran another subcommand) first casts its vote as "failed", so the others
  /// stop too; a rank that leaves in the middle of a run aborts the whole job (MPI_Abort): the
  /// store keeps every committed row and `--resume` finishes the run.
  ~MpiSession();

  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  /// True when this process is one of several MPI ranks.
  [[nodiscard]] bool active() const { return size_ > 1; }
  /// True on ranks other than 0 of an active session.
  [[nodiscard]] bool is_worker() const { return active() && rank_ != 0; }
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }

  /// On rank 0 of an active session: run_sweep(source, options) with the trials run by the
  /// workers (options.jobs is ignored). Same result, outputs and errors as run_sweep, plus
  /// griplab::InputError if a worker failed to load the experiment or resolved another one.
  /// Call once.
  [[nodiscard]] RunSummary run_sweep(const TrialSource& source, const RunOptions& options);

  /// On a worker: runs the trials rank 0 sends until it says stop. `options` is only used to
  /// check that this rank resolved the same experiment (experiment_text). Returns the exit
  /// code: 0, or 2 if the run did not start (rank 0 reports why). Call once.
  [[nodiscard]] int serve_trials(const TrialSource& source, const RunOptions& options);

 private:
  enum class Vote { all_ready, someone_failed, experiments_differ };
  enum class Stage { before_vote, running, done };

  /// The collective of protocol step 1; every rank calls it exactly once.
  Vote vote(bool loaded, std::uint64_t experiment_hash);

  int rank_ = 0;
  int size_ = 1;
  Stage stage_ = Stage::before_vote;
};

}  // namespace griplab::experiments
