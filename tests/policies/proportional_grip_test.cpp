// Tests policies/proportional_grip: LGC's Table II baseline, and how it differs from the
// load-grip filter when a slip makes the wrist load drop (§V.B).

#include "policies/proportional_grip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "policies/load_grip_filter.h"

namespace griplab::policies {
namespace {

std::vector<double> run(GripPolicy& policy, const std::vector<double>& loads_N) {
  std::vector<double> grips_N;
  for (std::size_t k = 0; k < loads_N.size(); ++k) {
    Observation input;
    input.t_s = static_cast<double>(k) * policy.period_s();
    input.wrist.load_N = loads_N[k];
    grips_N.push_back(policy.update(input));
  }
  return grips_N;
}

Observation load(double load_N) {
  Observation input;
  input.wrist.load_N = load_N;
  return input;
}

TEST(ProportionalGripTest, IsKLTimesLoadFlooredAtInitialGrip) {
  const ProportionalGripParams params;  // K_L 1.3, initial grip 0.5 N
  ProportionalGrip policy(params);
  EXPECT_EQ(policy.name(), "proportional");
  EXPECT_EQ(policy.period_s(), params.period_s);
  EXPECT_EQ(policy.update(load(0.0)), params.initial_grip_N);
  EXPECT_EQ(policy.update(load(-0.3)), params.initial_grip_N);
  EXPECT_EQ(policy.update(load(0.2)), params.initial_grip_N);  // 1.3 * 0.2 < 0.5
  EXPECT_EQ(policy.update(load(1.177)), params.K_L * 1.177);
  EXPECT_EQ(policy.update(load(10.0)), params.K_L * 10.0);
}

TEST(ProportionalGripTest, CeilingClampsOutput) {
  ProportionalGripParams params;
  params.grip_max_N = 2.0;
  ProportionalGrip policy(params);
  EXPECT_EQ(policy.update(load(10.0)), 2.0);
  EXPECT_EQ(policy.update(load(1.0)), params.K_L * 1.0);
}

// §V.B: "in an initial slip, when wrist force decreases so too does the proportional control
// output (reaching a minimum of the initial grip force). However ... the filter is able to
// prevent that initial slip by not responding immediately to any potential decreases in wrist
// force." Simulated: the load rises at 6 N/s while the object lifts, then the object slips and
// the load falls by 10 % within one period and stays there.
TEST(ProportionalGripTest, DropsWithLoadDuringSlipWhileFilterDoesNot) {
  const double h = 0.01;
  const double slope_N_per_s = 6.0;
  const int rise_samples = 20;  // 0.2 s = 4 tau
  std::vector<double> loads_N;
  for (int k = 0; k < rise_samples; ++k) loads_N.push_back(slope_N_per_s * h * k);
  const double peak_N = loads_N.back();
  const double slipping_N = 0.9 * peak_N;
  loads_N.resize(loads_N.size() + 10, slipping_N);
  const std::size_t slip = static_cast<std::size_t>(rise_samples);  // first sample after drop

  ProportionalGrip proportional(ProportionalGripParams{});
  LoadGripFilter filter(LoadGripFilterParams{});
  const auto p = run(proportional, loads_N);
  const auto f = run(filter, loads_N);

  // The proportional grip falls at once, by K_L times the load drop.
  EXPECT_DOUBLE_EQ(p[slip - 1] - p[slip], 1.3 * (peak_N - slipping_N));
  // The filter does not fall at once: it keeps rising (Eq. 3 moves by
  // b (F_new - F_old + 2 s tau) per sample, positive for a drop smaller than 2 s tau = 0.6 N).
  EXPECT_GT(f[slip], f[slip - 1]);
  // ... and it never falls while the object slips: the grip goes on rising towards K_L times
  // the (lower) slipping load, which the lagging filter had not reached yet.
  for (std::size_t k = slip; k < f.size(); ++k) {
    EXPECT_GT(f[k], f[k - 1]) << "k = " << k;
    EXPECT_EQ(p[k], p[slip]) << "k = " << k;
  }
}

// The bound behind the slip-prevention analysis (README, "Why Table II is not reproduced").
// Eq. 3's impulse response g[0] = b, g[j] = b (1 + p) p^(j-1) (p = -a in (0, 1)) is positive and
// sums to K_L, so for a load that is >= 0 and never falls, x[k] = sum_j g[j] F_L[k-j] <=
// K_L F_L[k]: with the same K_L and floor the filter's desired grip is at most the
// proportional's at every sample, and it can be above only after the load has fallen. Checked
// on 200 random non-decreasing load sequences (steps of up to 0.2 N, flat stretches included),
// then on one that falls.
TEST(ProportionalGripTest, FilterIsNeverAboveItUntilTheLoadFalls) {
  std::mt19937_64 rng(20170);
  std::uniform_real_distribution<double> step_N(-0.1, 0.2);  // < 0 -> a flat sample
  for (int sequence = 0; sequence < 200; ++sequence) {
    std::vector<double> loads_N{0.0};
    for (int k = 1; k < 300; ++k) loads_N.push_back(loads_N.back() + std::max(0.0, step_N(rng)));
    ProportionalGrip proportional(ProportionalGripParams{});
    LoadGripFilter filter(LoadGripFilterParams{});
    const auto p = run(proportional, loads_N);
    const auto f = run(filter, loads_N);
    for (std::size_t k = 0; k < loads_N.size(); ++k) {
      ASSERT_LE(f[k], p[k]) << "sequence " << sequence << ", k = " << k;
    }
  }
  // A load that rises to 1 N, then falls to 0.6 N: the filter is above at once after the fall.
  std::vector<double> loads_N;
  for (int k = 0; k <= 50; ++k) loads_N.push_back(0.02 * k);
  loads_N.resize(loads_N.size() + 5, 0.6);
  ProportionalGrip proportional(ProportionalGripParams{});
  LoadGripFilter filter(LoadGripFilterParams{});
  const auto p = run(proportional, loads_N);
  const auto f = run(filter, loads_N);
  EXPECT_LE(f[50], p[50]);
  EXPECT_GT(f[51], p[51]);
}

TEST(ProportionalGripTest, ResetIsBitIdentical) {
  ProportionalGrip policy(ProportionalGripParams{});
  std::vector<double> loads_N{0.0, 0.4, 1.0, 0.7, 2.0};
  const auto first = run(policy, loads_N);
  policy.reset();
  EXPECT_EQ(run(policy, loads_N), first);
}

TEST(ProportionalGripTest, RejectsInvalidParametersNamingKey) {
  auto message = [](const ProportionalGripParams& params) -> std::string {
    try {
      const ProportionalGrip policy(params);
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "";
  };
  ProportionalGripParams p;
  p.K_L = -1.0;
  EXPECT_NE(message(p).find("policy.K_L = -1: must be > 0"), std::string::npos);
  p = {};
  p.period_s = 0.0;
  EXPECT_NE(message(p).find("policy.period_s = 0: must be > 0"), std::string::npos);
  p = {};
  p.initial_grip_N = -0.1;
  EXPECT_NE(message(p).find("policy.initial_grip_N = -0.1: must be >= 0"), std::string::npos);
  p = {};
  p.grip_max_N = -2.0;
  EXPECT_NE(message(p).find("policy.grip_max_N = -2: must be > 0"), std::string::npos);
  p = {};
  p.grip_max_N = 0.25;
  EXPECT_NE(message(p).find("policy.grip_max_N = 0.25: must be >= policy.initial_grip_N = 0.5"),
            std::string::npos);
}

}  // namespace
}  // namespace griplab::policies
