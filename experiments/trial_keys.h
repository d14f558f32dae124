#pragma once
// The trial keys (trial_fields.h) read from a flat config and listed with their docs: the two
// visitors of visit_trial_fields.

#include "experiments/config_value.h"
#include "experiments/key_info.h"
#include "experiments/trial_fields.h"

#include <set>
#include <string>
#include <vector>

namespace griplab::experiments {

/// Every key a trial reads, with its default, unit, range and meaning (`griplab list keys`).
[[nodiscard]] std::vector<KeyInfo> list_trial_keys();

/// Reads every trial key present in `cfg` into `t` (types and choices checked: InputError
/// naming the origin, key and value); returns the keys it consumed.
[[nodiscard]] std::set<std::string> read_trial_settings(const FlatConfig& cfg, TrialSettings& t);

}  // namespace griplab::experiments
