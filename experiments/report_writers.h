#pragma once
// Reports of a run, read from its result store (SPEC §6): trials.csv, summary.json, summary.md.
//
// Every report is streamed from the store in trial order (memory grows with the number of
// groups, not of trials) and written atomically: it appears complete or not at all.
//
// Definitions used by the summaries
//   group         the source's TrialRow::group; its key is the object, the policy and the value
//                 of every swept parameter (taken from the group's first trial)
//   success       outcome == held. success_rate = held / trials, counting invalid trials as
//                 failures (a simulation failure is not a success of the policy), with the 95 %
//                 Wilson score interval of held out of trials
//   metrics       mean, sample std, min and max of each metric over the group's trials that are
//                 not invalid (a failed simulation's numbers are not measurements)
//   comparisons   for every pair of policies whose groups share all other key fields (object
//                 and swept parameters): success_rate_a - success_rate_b with its 95 % interval
//                 (Newcombe's hybrid score method); the array is empty with a single policy
// Trials whose run() threw (group kUnknownGroup) belong to no group; they are counted in the
// context ("trials_without_group") and listed in trials.csv with their exception text.

#include "experiments/result_store.h"
#include "experiments/run_context.h"
#include "experiments/statistics.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace griplab::experiments {

/// Writes a file that appears complete or not at all: the content goes to a temporary file
/// beside `target` (same directory, so the rename is atomic), and commit() flushes it to disk
/// and renames it over `target`. Without commit() (an exception, a kill) the target is left
/// as it was and the temporary is removed by the destructor.
class AtomicFile final {
 public:
  /// Throws std::runtime_error naming the file if the temporary cannot be created.
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  [[nodiscard]] std::ostream& stream() { return stream_; }
  /// Throws std::runtime_error naming the file if any write failed (e.g. a full disk).
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream stream_;
  bool committed_ = false;
};

/// Writes `content` to `target` through an AtomicFile.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

/// Whether trials.csv has the wall_s column, the only one that differs between identical runs.
enum class WallTime { include, omit };

/// The header of trials.csv: trial, group, seed, object, policy, the parameter keys, outcome,
/// slipped, damaged, peak_grip_N, final_grip_N, peak_contact_N, slip_mm, lift_mm, sim_s, the
/// measure keys, wall_s (unless omitted), invalid_reason.
[[nodiscard]] std::vector<std::string> trials_csv_columns(const StoreMeta& meta, WallTime wall);

/// Writes every stored trial as one CSV row (RFC 4180 quoting where needed), in trial order.
/// Booleans are 0/1, numbers are format_number() text; no comment line. Fields a trial without
/// group does not have (group, seed, object, policy, parameters) are empty.
void write_trials_csv(const ResultStore& store, const std::filesystem::path& file,
                      WallTime wall = WallTime::include);

/// The parameter key that chooses a trial's policy (TrialRow::policy holds its value).
inline constexpr std::string_view kPolicyNameKey = "policy.name";

/// The metrics summarized per group, in report order.
inline constexpr std::array<std::string_view, 6> kMetricNames = {
    "peak_grip_N", "final_grip_N", "peak_contact_N", "slip_mm", "lift_mm", "sim_s"};

/// Tallies of one group.
struct GroupSummary {
  std::uint64_t group = 0;
  std::string object;
  std::string policy;
  std::vector<ParameterValue> swept;  ///< one per StoreMeta::swept_keys, same order
  std::uint64_t trials = 0;
  std::uint64_t held = 0;
  std::uint64_t slipped = 0;
  std::uint64_t damaged = 0;
  std::uint64_t invalid = 0;
  std::uint64_t no_grasp = 0;  ///< the grasp stage found no pre-grasp (nothing simulated)
  std::array<RunningStats, kMetricNames.size()> metrics;  ///< over the simulated, valid trials
  std::vector<RunningStats> measures;  ///< per StoreMeta::measure_keys, over the trials measuring it

  /// held / trials (NaN without trials).
  [[nodiscard]] double success_rate() const;
  /// Wilson 95 % interval of held out of trials.
  [[nodiscard]] Interval success_ci95() const;
};

/// Policy A against policy B on one shared key.
struct PolicyComparison {
  std::size_t group_a = 0;  ///< index into SweepSummary::groups
  std::size_t group_b = 0;
  ProportionDifference difference;  ///< success_rate(a) - success_rate(b)
};

/// "75.0 % [30.1, 95.4]": a rate and its interval as the reports print them; "–" for NaN.
[[nodiscard]] std::string rate_with_ci(double rate, const Interval& ci);

/// Everything the summary reports and plots show, from one pass over the store.
struct SweepSummary {
  /// The store's meta, except that swept_keys leaves out "policy.name": a group's `policy`
  /// already names it, and with it in the key no two groups could ever be compared.
  StoreMeta meta;
  std::uint64_t trials_finished = 0;       ///< rows in the store
  std::uint64_t trials_without_group = 0;  ///< rows whose run() threw
  std::vector<GroupSummary> groups;        ///< ascending group index
  std::vector<PolicyComparison> comparisons;
};

/// Reads the store once and tallies every group and comparison.
[[nodiscard]] SweepSummary summarize(const ResultStore& store);

/// Text of a parameter value as reports show it (format_number() for numbers).
[[nodiscard]] std::string parameter_text(const ParameterValue& value);

/// summary.json per SPEC §6 (see the header comment for the definitions). The context object
/// also carries trial_count, trials_finished and trials_without_group.
void write_summary_json(const SweepSummary& summary, const RunContext& context,
                        const std::filesystem::path& file);

/// summary.md: the context block, one table per object, then the policy comparisons.
void write_summary_markdown(const SweepSummary& summary, const RunContext& context,
                            const std::filesystem::path& file);

}  // namespace griplab::experiments
