#include "policies/policy_registry.h"

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "policies/load_grip_filter.h"
#include "policies/open_loop_grip.h"
#include "policies/proportional_grip.h"
#include "policies/tacdexgrasp.h"
#include "policies/tactile_synergy.h"

namespace griplab::policies {
namespace {

/// One registered class that implements `Base`.
template <class Base>
struct Entry {
  std::string_view name;
  std::string_view description;
  std::vector<ParamInfo> (*describe)();
  ParamValues (*resolve)(const ParamValues&, MissingKeys);
  std::unique_ptr<Base> (*make)(const ParamValues&, MissingKeys);
};

template <class Base, class Leaf>
constexpr Entry<Base> entry() {
  using Params = typename Leaf::Params;
  return {
      Leaf::kName,
      Leaf::kDescription,
      &describe_params<Params>,
      [](const ParamValues& values, MissingKeys missing) {
        const auto params = params_from_values<Params>(values, missing, Leaf::kName);
        detail::throw_if_invalid(Leaf::kName, params.validate());
        return params_to_values(params);
      },
      [](const ParamValues& values, MissingKeys missing) -> std::unique_ptr<Base> {
        return std::make_unique<Leaf>(params_from_values<Params>(values, missing, Leaf::kName));
      },
  };
}

constexpr std::array kPolicies{
    entry<GripPolicy, LoadGripFilter>(),
    entry<GripPolicy, ProportionalGrip>(),
    entry<GripPolicy, OpenLoopGrip>(),
};

constexpr std::array kForceControllers{
    entry<GripForceController, IdealForceSource>(),
    entry<GripForceController, PdForceController>(),
};

/// One registered articulated-hand policy (hand_policy.h): built for a hand's size.
struct HandEntry {
  std::string_view name;
  std::string_view description;
  std::vector<ParamInfo> (*describe)();
  std::unique_ptr<HandPolicy> (*make)(const ParamValues&, const HandPolicyContext&);
  void (*check)(const ParamValues&);
};

template <class Leaf>
constexpr HandEntry hand_entry() {
  using Params = typename Leaf::Params;
  return {Leaf::kName, Leaf::kDescription, &describe_params<Params>,
          [](const ParamValues& values, const HandPolicyContext& context) -> std::unique_ptr<HandPolicy> {
            const auto params = params_from_values<Params>(values, MissingKeys::use_defaults, Leaf::kName);
            if constexpr (std::is_constructible_v<Leaf, const Params&, const HandPolicyContext&>) {
              return std::make_unique<Leaf>(params, context);
            } else {
              return std::make_unique<Leaf>(params, context.joints, context.sensors);
            }
          },
          [](const ParamValues& values) {
            const auto params = params_from_values<Params>(values, MissingKeys::use_defaults, Leaf::kName);
            detail::throw_if_invalid(Leaf::kName, params.validate());
          }};
}

constexpr std::array kHandPolicies{
    hand_entry<TacDexGrasp>(),
    hand_entry<TactileSynergy>(),
};

template <class E, std::size_t N>
std::vector<RegistryEntryInfo> infos(const std::array<E, N>& entries) {
  std::vector<RegistryEntryInfo> result;
  for (const auto& e : entries) result.push_back({e.name, e.description});
  return result;
}

/// What a table holds, for messages.
struct Kind {
  std::string_view singular;
  std::string_view plural;
};

/// The entry named `name`, or std::invalid_argument listing the valid names.
template <class E, std::size_t N>
const E& find(const std::array<E, N>& entries, const Kind& kind, std::string_view name) {
  std::array<std::string_view, N> names{};
  for (std::size_t i = 0; i < N; ++i) {
    if (entries[i].name == name) return entries[i];
    names[i] = entries[i].name;
  }
  std::string message = "unknown " + std::string(kind.singular) + " \"" + std::string(name) + "\"";
  if (const auto match = detail::closest_key(name, names); !match.empty()) {
    message += " (did you mean \"" + std::string(match) + "\"?)";
  }
  message += "; valid " + std::string(kind.plural) + ": ";
  for (std::size_t i = 0; i < N; ++i) message += (i > 0 ? ", " : "") + std::string(names[i]);
  throw std::invalid_argument(message);
}

constexpr Kind kPolicyKind{"policy", "policies"};
constexpr Kind kControllerKind{"force controller", "force controllers"};
constexpr Kind kHandPolicyKind{"hand policy", "hand policies"};

}  // namespace

std::vector<RegistryEntryInfo> list_policies() { return infos(kPolicies); }

std::vector<ParamInfo> policy_params(std::string_view policy) {
  return find(kPolicies, kPolicyKind, policy).describe();
}

std::unique_ptr<GripPolicy> make_policy(std::string_view policy, const ParamValues& values,
                                        MissingKeys missing) {
  return find(kPolicies, kPolicyKind, policy).make(values, missing);
}

ParamValues resolve_policy_params(std::string_view policy, const ParamValues& values,
                                  MissingKeys missing) {
  return find(kPolicies, kPolicyKind, policy).resolve(values, missing);
}

std::vector<RegistryEntryInfo> list_force_controllers() { return infos(kForceControllers); }

std::vector<ParamInfo> force_controller_params(std::string_view controller) {
  return find(kForceControllers, kControllerKind, controller).describe();
}

std::unique_ptr<GripForceController> make_force_controller(std::string_view controller,
                                                           const ParamValues& values,
                                                           MissingKeys missing) {
  return find(kForceControllers, kControllerKind, controller).make(values, missing);
}

ParamValues resolve_force_controller_params(std::string_view controller, const ParamValues& values,
                                            MissingKeys missing) {
  return find(kForceControllers, kControllerKind, controller).resolve(values, missing);
}

std::vector<RegistryEntryInfo> list_hand_policies() { return infos(kHandPolicies); }

std::vector<ParamInfo> hand_policy_params(std::string_view policy) {
  return find(kHandPolicies, kHandPolicyKind, policy).describe();
}

std::unique_ptr<HandPolicy> make_hand_policy(std::string_view policy, const ParamValues& values,
                                             const HandPolicyContext& context) {
  return find(kHandPolicies, kHandPolicyKind, policy).make(values, context);
}

void check_hand_policy_params(std::string_view policy, const ParamValues& values) {
  find(kHandPolicies, kHandPolicyKind, policy).check(values);
}

}  // namespace griplab::policies
