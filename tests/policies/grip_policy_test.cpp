// Tests the GripPolicy interface contract (policies/grip_policy.h) on every registered policy,
// through the base class only.

#include "policies/grip_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "policies/policy_registry.h"

namespace griplab::policies {
namespace {

/// A lift, a slip and a refill: loads that exercise every policy's state.
std::vector<Observation> readings(double period_s) {
  std::vector<Observation> inputs;
  for (int k = 0; k < 400; ++k) {
    Observation input;
    input.t_s = k * period_s;
    input.wrist.load_N = k < 100 ? 0.012 * k : 1.2 - 0.3 * std::sin(0.07 * k);
    input.tactile.assign(2, TactileObservation{.normal_N = 0.5 + 0.001 * k});
    input.wrist.f_S = Eigen::Vector3d(0.01 * k, 0.0, -input.wrist.load_N);
    inputs.push_back(input);
  }
  return inputs;
}

std::vector<double> run(GripPolicy& policy, const std::vector<Observation>& inputs) {
  std::vector<double> grips_N;
  for (const auto& input : inputs) grips_N.push_back(policy.update(input));
  return grips_N;
}

TEST(GripPolicyTest, EveryPolicyHonoursTheContract) {
  for (const auto& info : list_policies()) {
    const auto policy = make_policy(info.name, {});
    EXPECT_EQ(policy->name(), info.name);
    ASSERT_GT(policy->period_s(), 0.0) << info.name;
    const auto inputs = readings(policy->period_s());
    const auto first = run(*policy, inputs);
    for (const double grip : first) {
      ASSERT_TRUE(std::isfinite(grip)) << info.name;
      ASSERT_GE(grip, 0.0) << info.name;
    }
    policy->reset();
    EXPECT_EQ(run(*policy, inputs), first) << info.name << ": reset is not bit-identical";
    const auto fresh = make_policy(info.name, {});
    EXPECT_EQ(run(*fresh, inputs), first) << info.name;
  }
}

}  // namespace
}  // namespace griplab::policies
