// Tests policies/policy_registry: names -> factories, parameter parsing, errors and listings.

#include "policies/policy_registry.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "policies/load_grip_filter.h"
#include "policies/open_loop_grip.h"
#include "policies/proportional_grip.h"

namespace griplab::policies {
namespace {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PolicyRegistryTest, ListsThePoliciesWithDescriptions) {
  const auto policies = list_policies();
  ASSERT_EQ(policies.size(), 3U);
  EXPECT_EQ(policies[0].name, "load_grip_filter");
  EXPECT_EQ(policies[1].name, "proportional");
  EXPECT_EQ(policies[2].name, "open_loop");
  for (const auto& policy : policies) {
    EXPECT_FALSE(policy.description.empty());
    EXPECT_EQ(policy.description.find('\n'), std::string_view::npos);  // one line
  }
}

TEST(PolicyRegistryTest, MakesEachPolicyWithDefaults) {
  for (const auto& info : list_policies()) {
    const auto policy = make_policy(info.name, {});
    ASSERT_NE(policy, nullptr);
    EXPECT_EQ(policy->name(), info.name);
  }
}

TEST(PolicyRegistryTest, ParsesParameterValues) {
  const auto policy = make_policy(
      "load_grip_filter",
      {{"K_L", 2.0}, {"tau_s", 0.1}, {"period_s", 0.005}, {"initial_grip_N", 0.25}});
  const auto* filter = dynamic_cast<const LoadGripFilter*>(policy.get());
  ASSERT_NE(filter, nullptr);
  EXPECT_EQ(filter->params().K_L, 2.0);
  EXPECT_EQ(filter->params().tau_s, 0.1);
  EXPECT_EQ(filter->params().period_s, 0.005);
  EXPECT_EQ(filter->params().initial_grip_N, 0.25);
  EXPECT_EQ(filter->params().grip_max_N, std::numeric_limits<double>::infinity());

  const auto open = make_policy("open_loop", {{"grip_N", 2.0}});
  EXPECT_EQ(open->update(Observation{}), 2.0);
  const auto proportional = make_policy("proportional", {{"K_L", 1.0}, {"grip_max_N", 3.0}});
  Observation heavy;
  heavy.wrist.load_N = 10.0;
  EXPECT_EQ(proportional->update(heavy), 3.0);
}

TEST(PolicyRegistryTest, UnknownPolicyListsValidNames) {
  const auto message = error_of([] { (void)make_policy("load_grip_filtre", {}); });
  EXPECT_TRUE(contains(message, "unknown policy \"load_grip_filtre\"")) << message;
  EXPECT_TRUE(contains(message, "did you mean \"load_grip_filter\"")) << message;
  EXPECT_TRUE(contains(message, "valid policies: load_grip_filter, proportional, open_loop"))
      << message;
  EXPECT_FALSE(error_of([] { (void)policy_params("pid"); }).empty());
  EXPECT_FALSE(error_of([] { (void)resolve_policy_params("pid", {}); }).empty());
}

TEST(PolicyRegistryTest, UnknownKeyListsValidKeys) {
  // A key of another policy: grip_N belongs to open_loop.
  const auto message = error_of([] {
    (void)make_policy("load_grip_filter", {{"K_L", 1.3},
                                           {"tau_s", 0.05},
                                           {"period_s", 0.01},
                                           {"initial_grip_N", 0.5},
                                           {"grip_N", 2.0}});
  });
  EXPECT_TRUE(contains(message, "load_grip_filter: unknown parameter policy.grip_N")) << message;
  EXPECT_TRUE(contains(message, "valid parameters: policy.K_L, policy.tau_s, policy.period_s, "
                                "policy.initial_grip_N, policy.grip_max_N"))
      << message;
  const auto typo = error_of([] { (void)make_policy("proportional", {{"k_l", 1.3}}); });
  EXPECT_TRUE(contains(typo, "did you mean policy.K_L?")) << typo;
}

TEST(PolicyRegistryTest, MissingKeysRejectedWhenAsked) {
  const auto message = error_of(
      [] { (void)make_policy("load_grip_filter", {{"K_L", 1.3}}, MissingKeys::reject); });
  EXPECT_TRUE(contains(message, "missing parameter(s) policy.tau_s, policy.period_s, "
                                "policy.initial_grip_N, policy.grip_max_N"))
      << message;
  EXPECT_TRUE(contains(message, "valid parameters: policy.K_L")) << message;
  EXPECT_NO_THROW((void)make_policy("open_loop", {{"grip_N", 1.0}, {"period_s", 0.01}},
                                    MissingKeys::reject));
}

TEST(PolicyRegistryTest, BadValuesNameTheKey) {
  const auto message =
      error_of([] { (void)make_policy("load_grip_filter", {{"K_L", -1.0}, {"tau_s", 0.0}}); });
  EXPECT_TRUE(contains(message, "policy.K_L = -1: must be > 0")) << message;
  EXPECT_TRUE(contains(message, "policy.tau_s = 0: must be > 0")) << message;
  EXPECT_TRUE(contains(error_of([] { (void)resolve_policy_params("open_loop", {{"grip_N", -1}}); }),
                       "policy.grip_N = -1: must be >= 0"));
}

TEST(PolicyRegistryTest, ParamListingComesFromTheFieldTable) {
  const auto fields = policy_params("load_grip_filter");
  ASSERT_EQ(fields.size(), LoadGripFilterParams::fields().size());
  const LoadGripFilterParams defaults;
  EXPECT_EQ(fields[0].key, "K_L");
  EXPECT_EQ(fields[0].default_value, defaults.K_L);
  EXPECT_EQ(fields[1].key, "tau_s");
  EXPECT_EQ(fields[1].unit, "s");
  EXPECT_EQ(fields[1].default_value, defaults.tau_s);
  for (const auto& field : fields) {
    EXPECT_FALSE(field.description.empty()) << field.key;
    EXPECT_FALSE(field.unit.empty()) << field.key;
    EXPECT_FALSE(field.valid_range.empty()) << field.key;
  }
  EXPECT_EQ(policy_params("proportional").size(), ProportionalGripParams::fields().size());
  EXPECT_EQ(policy_params("open_loop").size(), OpenLoopGripParams::fields().size());
}

TEST(PolicyRegistryTest, ResolveFillsDefaultsForEchoing) {
  const auto values = resolve_policy_params("load_grip_filter", {{"K_L", 1.6}});
  ASSERT_EQ(values.size(), 5U);
  EXPECT_EQ(values.at("K_L"), 1.6);
  EXPECT_EQ(values.at("tau_s"), 0.05);
  EXPECT_EQ(values.at("period_s"), 0.01);
  EXPECT_EQ(values.at("initial_grip_N"), 0.5);
  EXPECT_EQ(values.at("grip_max_N"), std::numeric_limits<double>::infinity());
  // What was echoed builds the same policy, strictly.
  EXPECT_NO_THROW((void)make_policy("load_grip_filter", values, MissingKeys::reject));
}

TEST(PolicyRegistryTest, ForceControllers) {
  const auto controllers = list_force_controllers();
  ASSERT_EQ(controllers.size(), 2U);
  EXPECT_EQ(controllers[0].name, "ideal");
  EXPECT_EQ(controllers[1].name, "pd");
  const auto pd = make_force_controller("pd", {{"Kp_per_s", 2.0}});
  EXPECT_EQ(pd->name(), "pd");
  EXPECT_EQ(pd->period_s(), 0.02);
  EXPECT_EQ(resolve_force_controller_params("pd", {}).at("Kd_per_s"), 5.0);
  EXPECT_EQ(force_controller_params("ideal").size(), 1U);
  const auto message = error_of([] { (void)make_force_controller("pid", {}); });
  EXPECT_TRUE(contains(message, "unknown force controller \"pid\"")) << message;
  EXPECT_TRUE(contains(message, "valid force controllers: ideal, pd")) << message;
  const auto bad = error_of([] { (void)make_force_controller("pd", {{"Kp", 3.0}}); });
  EXPECT_TRUE(contains(bad, "unknown parameter force_controller.Kp")) << bad;
}

}  // namespace
}  // namespace griplab::policies
