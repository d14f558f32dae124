#pragma once
// An experiment file (SPEC §5), parsed and flattened.
//
//   [experiment]  name, description, trials_per_group, seed
//   [world] [hand] [object] [scene] [protocol] [sensors.*] [grip] [policy] [force_controller]
//                 fixed values, by dotted key (see `griplab list keys`)
//   [sweep]       grid axes: "key" = [v1, v2, ...] or { start, stop, step }; a value may be
//                 an inline table { value = v, "other.key" = x } that sets other keys with it
//   [report]      table = "bands" (a paper-layout table appended to summary.md) or "league"
//                 (league.md, experiments/league_report.h), key = "...", families = "...",
//                 trace_trials = [i, j, ...] (trials whose force traces are overlaid in
//                 plots/traces.svg after a run, experiments/trace_overlay.h)
//   [random]      per-trial draws: "key" = { relative = r, min = lo, max = hi } | { uniform = [lo, hi] } |
//                 { normal = [mean, std], min = lo, max = hi } | { log_uniform = [lo, hi] } |
//                 { choice = [a, b, ...] }
//
// Groups are the points of the grid, the last axis (in key order) varying fastest; every
// group runs `trials_per_group` trials. Trial t belongs to group t / trials_per_group.

#include "experiments/config_value.h"
#include "experiments/key_info.h"
#include "experiments/paper_tables.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace griplab::experiments {

/// A named group of object cards, for the league's column blocks (league_report.h).
struct ObjectFamily {
  std::string name;
  std::vector<std::string> objects;
};

struct SweepAxis {
  std::string key;
  std::vector<ConfigValue> values;
  /// Per value, the settings that come with it: an axis value written as an inline table
  /// { value = v, "other.key" = x, ... } sets the other keys at that grid point too (a league's
  /// policy brings its hand). Empty tables for plain values; the same length as `values`.
  std::vector<FlatConfig> linked;
};

enum class DistributionKind { relative, uniform, normal, log_uniform, choice };

struct RandomDraw {
  std::string key;
  DistributionKind kind = DistributionKind::uniform;
  double a = 0.0;  ///< relative: half-width fraction; uniform/log_uniform: lo; normal: mean
  double b = 0.0;  ///< uniform/log_uniform: hi; normal: std
  double min = -1e300;  ///< normal, relative: clamp bounds
  double max = 1e300;
  std::vector<ConfigValue> choices;
  std::string origin;
};

/// Size bounds, checked before anything is allocated for them (README, "Limits"): values of
/// one range axis, grid points, and trials. The last two can be raised in the file's
/// [experiment] table (max_groups, max_trials) or with --set.
inline constexpr std::uint64_t kMaxAxisValues = 100000;
inline constexpr std::uint64_t kDefaultMaxGroups = 1000000;
inline constexpr std::uint64_t kDefaultMaxTrials = 1000000000;

struct ExperimentFile {
  std::filesystem::path path;
  std::string name;
  std::string description;
  std::uint64_t trials_per_group = 1;
  std::uint64_t seed = 1;
  std::uint64_t max_groups = kDefaultMaxGroups;
  std::uint64_t max_trials = kDefaultMaxTrials;
  /// [experiment] paired_axes: swept keys whose values share their trials' seeds, so that
  /// groups differing only along them draw the same masses, friction and noise (a paired
  /// comparison). Empty: every trial has its own seed.
  std::vector<std::string> paired_axes;
  FlatConfig fixed;                 ///< every value that is neither swept nor random
  std::vector<SweepAxis> sweep;     ///< in key order
  std::vector<RandomDraw> random;   ///< in key order
  std::string text;                 ///< the file's text followed by the --set overrides
  PaperTable report_table = PaperTable::none;
  std::string report_key;           ///< the swept key the paper table is laid out by
  std::vector<ObjectFamily> report_families;  ///< [report] families (league.md)
  /// Trial indices to trace after an unsharded run, each < trial_count(), none twice.
  std::vector<std::uint64_t> trace_trials;
  /// Set (to one line for the user) when the file's trace_trials were dropped because
  /// --trials or --set changed how the trials are numbered, so that the indices would name
  /// other trials; a `--set report.trace_trials=[...]` chooses trials of the new numbering.
  std::string trace_trials_dropped;
  /// Trial indices drawn after an unsharded run (experiments/snapshot.h, stage snapshots),
  /// checked and dropped as trace_trials are.
  std::vector<std::uint64_t> snapshot_trials;
  std::string snapshot_trials_dropped;

  [[nodiscard]] std::uint64_t group_count() const;
  [[nodiscard]] std::uint64_t trial_count() const { return group_count() * trials_per_group; }
};

/// The keys of an experiment file's [experiment] and [report] tables, for `griplab list keys`.
[[nodiscard]] std::vector<KeyInfo> experiment_file_keys();

/// Where experiments and object cards live: $GRIPLAB_HOME, else the source tree.
[[nodiscard]] std::filesystem::path griplab_home();

/// Resolves an experiment argument: an existing path, or a name in experiments/.
[[nodiscard]] std::filesystem::path find_experiment(const std::string& name_or_path);

/// Loads and flattens an experiment file and applies `--set KEY=VALUE` overrides (a set on a
/// swept or random key replaces it with the one value; `report.trace_trials` takes a list).
/// Throws InputError (file:line or key).
[[nodiscard]] ExperimentFile load_experiment(const std::filesystem::path& path,
                                             const std::vector<std::string>& overrides);

/// Flattens one TOML file into dotted keys (used for object cards too). Throws InputError.
[[nodiscard]] FlatConfig load_flat_toml(const std::filesystem::path& path,
                                        const std::string& key_prefix);

}  // namespace griplab::experiments
