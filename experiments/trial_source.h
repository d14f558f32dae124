#pragma once
// What the sweep runner needs from an experiment: a fixed, indexed list of trials.
//
// `run(i)` is a pure function of the experiment, the master seed and `i`: it builds its own
// world, draws from its own generator and shares no mutable state, so trials may run in any
// order, on any thread, process or shard, and give identical rows.

#include "experiments/trial_row.h"

#include <cstdint>
#include <string>
#include <vector>

namespace griplab::experiments {

class TrialSource {
 public:
  virtual ~TrialSource() = default;

  /// Name of the experiment (the file stem, e.g. "kl_sweep").
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual std::uint64_t trial_count() const = 0;
  [[nodiscard]] virtual std::uint64_t master_seed() const = 0;
  /// Dotted names of every parameter column, in the order of TrialRow::parameters.
  [[nodiscard]] virtual std::vector<std::string> parameter_keys() const = 0;
  /// The subset of parameter_keys() that defines a group (grid axes), in the same order.
  [[nodiscard]] virtual std::vector<std::string> swept_keys() const = 0;
  /// Names of the protocol's own measures, in the order of TrialMetrics::measures (columns
  /// after sim_s in trials.csv); none by default.
  [[nodiscard]] virtual std::vector<std::string> measure_keys() const { return {}; }
  /// Runs trial `trial` (0 <= trial < trial_count()) to completion.
  [[nodiscard]] virtual TrialRow run(std::uint64_t trial) const = 0;
};

}  // namespace griplab::experiments
