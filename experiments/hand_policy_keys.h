#pragma once
// Which policy keys an articulated hand takes (hand_trial.h). It runs the pre-computed squeeze
// (the default) or a hand policy (policies/hand_policy.h), named by `policy.name`; the pinch
// gripper's grip and force-controller keys never apply to it.

#include "experiments/config_value.h"

#include <string>
#include <string_view>

namespace griplab::experiments {

/// The policy of an articulated hand: `policy.name` if given, else the pre-computed squeeze.
[[nodiscard]] std::string hand_policy_name(const FlatConfig& cfg);

/// Whether `name` is a policy some trial may run (grip, hand, or the pre-computed squeeze).
[[nodiscard]] bool is_known_policy(std::string_view name);

/// Throws InputError for a key an articulated hand running `policy` does not take: grip.* and
/// force_controller.* always, and the running policy's own policy.* keys under the squeeze.
/// A key of another named policy ("policy.NAME.param") is left to the comparison.
void refuse_grip_keys(const FlatConfig& cfg, const std::string& policy);

}  // namespace griplab::experiments
