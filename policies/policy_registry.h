#pragma once
// The names experiment files use for policies and force loops, and their factories.
//
// One table per kind (in policy_registry.cpp) maps a name to the class that implements it; each
// class's parameter struct carries its own field table (policies/param_fields.h), which drives
// parsing, validation, listing and echoing. Keys in a ParamValues map have no prefix
// ({"K_L": 1.3}); error messages show them as the experiment file spells them ("policy.K_L").
//
//   policies:          "load_grip_filter" (LoadGripFilter), "proportional" (ProportionalGrip),
//                      "open_loop" (OpenLoopGrip)
//   force controllers: "ideal" (IdealForceSource), "pd" (PdForceController)
//   hand policies:     "tacdexgrasp" (TacDexGrasp), "tactile_synergy" (TactileSynergy), for
//                      articulated hands (hand_policy.h)
//
// Every function throws std::invalid_argument for an unknown name (listing the valid names), an
// unknown key or, with MissingKeys::reject, a missing key (listing the valid keys), and for bad
// values (naming every bad key, its value and the valid range).

#include <memory>
#include <string_view>
#include <vector>

#include "policies/grip_force_controller.h"
#include "policies/grip_policy.h"
#include "policies/hand_policy.h"
#include "policies/param_fields.h"

namespace griplab::policies {

/// A registered name with its one-line description.
struct RegistryEntryInfo {
  std::string_view name;
  std::string_view description;
};

/// The registered policies, in a fixed order.
[[nodiscard]] std::vector<RegistryEntryInfo> list_policies();
/// The parameter fields of `policy` (key, default, unit, description, valid range).
[[nodiscard]] std::vector<ParamInfo> policy_params(std::string_view policy);
/// Builds the policy named `policy` from `values`.
[[nodiscard]] std::unique_ptr<GripPolicy> make_policy(
    std::string_view policy, const ParamValues& values,
    MissingKeys missing = MissingKeys::use_defaults);
/// Every parameter of `policy` as it would be built from `values` (defaults filled in,
/// validated): what a run echoes into its results.
[[nodiscard]] ParamValues resolve_policy_params(std::string_view policy, const ParamValues& values,
                                                MissingKeys missing = MissingKeys::use_defaults);

/// The registered force controllers, in a fixed order.
[[nodiscard]] std::vector<RegistryEntryInfo> list_force_controllers();
/// The parameter fields of `controller`.
[[nodiscard]] std::vector<ParamInfo> force_controller_params(std::string_view controller);
/// Builds the force controller named `controller` from `values`.
[[nodiscard]] std::unique_ptr<GripForceController> make_force_controller(
    std::string_view controller, const ParamValues& values,
    MissingKeys missing = MissingKeys::use_defaults);
/// Every parameter of `controller` as it would be built from `values`.
[[nodiscard]] ParamValues resolve_force_controller_params(
    std::string_view controller, const ParamValues& values,
    MissingKeys missing = MissingKeys::use_defaults);

/// The registered articulated-hand policies, in a fixed order.
[[nodiscard]] std::vector<RegistryEntryInfo> list_hand_policies();
/// The parameter fields of hand policy `policy`.
[[nodiscard]] std::vector<ParamInfo> hand_policy_params(std::string_view policy);
/// Builds hand policy `policy` from `values` (defaults for keys not given) for `context`.
[[nodiscard]] std::unique_ptr<HandPolicy> make_hand_policy(std::string_view policy, const ParamValues& values,
                                                           const HandPolicyContext& context);
/// Checks `values` for hand policy `policy` (unknown keys, ranges) without building it.
void check_hand_policy_params(std::string_view policy, const ParamValues& values);

}  // namespace griplab::policies
