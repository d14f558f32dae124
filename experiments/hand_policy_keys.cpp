#include "experiments/hand_policy_keys.h"

#include "engine/input_error.h"
#include "experiments/hand_trial.h"
#include "policies/policy_registry.h"

#include <algorithm>
#include <variant>

namespace griplab::experiments {

std::string hand_policy_name(const FlatConfig& cfg) {
  const auto it = cfg.find("policy.name");
  if (it == cfg.end()) return kPrecomputedSqueeze;
  return it->second.is_text() ? std::get<std::string>(it->second.value) : it->second.to_text();
}

bool is_known_policy(std::string_view name) {
  if (name == kPrecomputedSqueeze) return true;
  for (const auto& list : {policies::list_policies(), policies::list_hand_policies()}) {
    if (std::any_of(list.begin(), list.end(), [&](const auto& p) { return p.name == name; })) return true;
  }
  return false;
}

void refuse_grip_keys(const FlatConfig& cfg, const std::string& policy) {
  for (const auto& [key, value] : cfg) {
    const bool own_policy_key = key.starts_with("policy.") && key != "policy.name" &&
                                !is_known_policy(key.substr(7, key.find('.', 7) - 7));
    const bool refused = key.starts_with("force_controller.") || key.starts_with("grip.") ||
                         (policy == kPrecomputedSqueeze && own_policy_key);
    if (refused) {
      throw InputError(value.origin + ": " + key + ": an articulated hand (hand.card = " +
                       cfg.at("hand.card").to_text() + ") running " + policy +
                       " takes no such key; grip policies and force controllers apply to the pinch gripper");
    }
  }
}

}  // namespace griplab::experiments
