#pragma once
// One finished trial as stored and reported (one row of trials.csv, SPEC §6).

#include "engine/trial_outcome.h"

#include <cstdint>
#include <string>
#include <vector>

namespace griplab::experiments {

/// A swept or randomized parameter's value in one trial, by dotted name (`policy.K_L`).
/// Numbers are kept as double; choices (an object name, a mesh path) as text.
struct ParameterValue {
  std::string key;
  bool is_text = false;
  double number = 0.0;
  std::string text;
};

struct TrialRow {
  std::uint64_t trial = 0;  ///< global trial index, 0-based
  std::uint64_t group = 0;  ///< index of the group (object x policy x grid point), 0-based
  std::uint64_t seed = 0;   ///< the trial's own seed, derived from (master seed, trial)
  std::string object;
  std::string policy;
  std::vector<ParameterValue> parameters;  ///< same keys in the same order for every row
  engine::Outcome outcome = engine::Outcome::held;
  engine::TrialMetrics metrics;
  double wall_s = 0.0;  ///< wall-clock time of the trial; the only non-deterministic field
};

}  // namespace griplab::experiments
