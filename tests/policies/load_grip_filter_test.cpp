// Tests policies/load_grip_filter: LGC's Eq. 3 against its closed-form discrete response, the
// continuous filter of Eq. 2, and the behaviours the paper relies on (§III.C-D).

#include "policies/load_grip_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace griplab::policies {
namespace {

constexpr double kClosedFormRelTol = 1e-12;   ///< recursion vs closed form, relative
constexpr double kSteadyStateRelTol = 1e-12;  ///< after 100 tau, relative to K_L F
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Runs `policy` on one load per period, from its current state; returns F_GP per period.
std::vector<double> run(GripPolicy& policy, const std::vector<double>& loads_N) {
  std::vector<double> grips_N;
  grips_N.reserve(loads_N.size());
  for (std::size_t k = 0; k < loads_N.size(); ++k) {
    Observation input;
    input.t_s = static_cast<double>(k) * policy.period_s();
    input.wrist.load_N = loads_N[k];
    grips_N.push_back(policy.update(input));
  }
  return grips_N;
}

/// Closed-form response of Eq. 3 from rest to F_L[k] = F for k >= 0 (F_L[-1] = 0, y[-1] = 0).
/// With a = (h - 2 tau)/(h + 2 tau), b = K_L h/(h + 2 tau) and p = -a:
///   y[0] = b F;  for k >= 1, y[k] = p y[k-1] + 2 b F, whose fixed point is
///   2 b F / (1 - p) = K_L F. So y[k] - K_L F = p^k (y[0] - K_L F) = -p^k K_L F (1 - b / K_L),
///   and 1 - b / K_L = 2 tau / (h + 2 tau):
///   y[k] = K_L F (1 - 2 tau / (h + 2 tau) p^k),   p = (2 tau - h) / (2 tau + h).
double closed_form_step(const LoadGripFilterParams& p, double load_N, int k) {
  const double h = p.period_s;
  const double tau = p.tau_s;
  const double pole = (2.0 * tau - h) / (2.0 * tau + h);
  return p.K_L * load_N * (1.0 - 2.0 * tau / (h + 2.0 * tau) * std::pow(pole, k));
}

/// Eq. 3 with no floor: the filter state x itself.
LoadGripFilterParams unfloored(LoadGripFilterParams params) {
  params.initial_grip_N = 0.0;
  return params;
}

TEST(LoadGripFilterTest, CoefficientsAreThoseOfEq3) {
  const LoadGripFilterParams params;  // K_L 1.3, tau 0.05 s, h 0.01 s
  const LoadGripFilter filter(params);
  const double h = params.period_s;
  const double tau = params.tau_s;
  EXPECT_DOUBLE_EQ(filter.input_gain(), params.K_L * h / (h + 2.0 * tau));
  EXPECT_DOUBLE_EQ(filter.feedback_coefficient(), (h - 2.0 * tau) / (h + 2.0 * tau));
  EXPECT_EQ(filter.name(), "load_grip_filter");
  EXPECT_EQ(filter.period_s(), h);
}

TEST(LoadGripFilterTest, StepResponseEqualsClosedFormDiscreteResponse) {
  const double load_N = 1.177;  // 120 g ball
  for (const auto& [h, tau] : {std::pair{0.01, 0.05}, std::pair{0.001, 0.05}, std::pair{0.01, 0.2},
                               std::pair{0.019, 0.01}}) {
    LoadGripFilterParams params;
    params.period_s = h;
    params.tau_s = tau;
    LoadGripFilter filter(unfloored(params));
    const int samples = static_cast<int>(20.0 * tau / h) + 10;
    const auto grips = run(filter, std::vector<double>(static_cast<std::size_t>(samples), load_N));
    for (int k = 0; k < samples; ++k) {
      const double expected = closed_form_step(params, load_N, k);
      ASSERT_NEAR(grips[static_cast<std::size_t>(k)], expected,
                  kClosedFormRelTol * std::abs(expected))
          << "h = " << h << " s, tau = " << tau << " s, k = " << k;
    }
  }
}

TEST(LoadGripFilterTest, StepResponseWithInitialGripIsTheFlooredClosedForm) {
  const LoadGripFilterParams params;  // initial grip 0.5 N
  const double load_N = 1.177;
  LoadGripFilter filter(params);
  const auto grips = run(filter, std::vector<double>(100, load_N));
  for (int k = 0; k < 100; ++k) {
    const double expected = std::max(params.initial_grip_N, closed_form_step(params, load_N, k));
    ASSERT_NEAR(grips[static_cast<std::size_t>(k)], expected,
                kClosedFormRelTol * std::abs(expected))
        << "k = " << k;
  }
}

TEST(LoadGripFilterTest, SteadyStateIsKLTimesLoad) {
  const LoadGripFilterParams params;
  const int samples = static_cast<int>(100.0 * params.tau_s / params.period_s);
  for (const double load_N : {0.5, 1.177, 10.0}) {
    LoadGripFilter filter(unfloored(params));
    const auto grips = run(filter, std::vector<double>(static_cast<std::size_t>(samples), load_N));
    EXPECT_NEAR(grips.back(), params.K_L * load_N, kSteadyStateRelTol * params.K_L * load_N);
  }
}

// Eq. 3 with F_L[-1] = 0 treats the step as a ramp between samples -1 and 0, i.e. (to second
// order) a step at t = -h/2. Against the continuous response of Eq. 2 to that step,
// K_L F (1 - exp(-(t + h/2)/tau)), the bilinear transform errs by at most r^2/2 of K_L F with
// r = h / (2 tau): at k = 0 the error is exp(-r) - 1/(1 + r) = r^2/2 - O(r^3), and later
// samples decay faster than the pole's phase error (2 r^3 / 3 per sample) accumulates.
TEST(LoadGripFilterTest, MatchesContinuousStepResponseWithinBilinearError) {
  const double load_N = 1.177;
  auto max_error = [&](double h) {
    LoadGripFilterParams params;
    params.period_s = h;
    LoadGripFilter filter(unfloored(params));
    const int samples = static_cast<int>(20.0 * params.tau_s / h);
    const auto grips = run(filter, std::vector<double>(static_cast<std::size_t>(samples), load_N));
    double worst = 0.0;
    for (int k = 0; k < samples; ++k) {
      const double t_s = static_cast<double>(k) * h + 0.5 * h;
      const double continuous = params.K_L * load_N * (1.0 - std::exp(-t_s / params.tau_s));
      worst = std::max(worst, std::abs(grips[static_cast<std::size_t>(k)] - continuous));
    }
    const double r = h / (2.0 * params.tau_s);
    const double bilinear_tolerance = 0.5 * r * r * params.K_L * load_N;
    EXPECT_LE(worst, bilinear_tolerance) << "h = " << h << " s";
    return worst;
  };
  const double error_100_hz = max_error(0.01);
  const double error_1_khz = max_error(0.001);
  // Second order in h: ten times finer sampling, about a hundred times smaller error.
  constexpr double kSecondOrderRatioMin = 50.0;
  constexpr double kSecondOrderRatioMax = 200.0;
  EXPECT_GT(error_100_hz / error_1_khz, kSecondOrderRatioMin);
  EXPECT_LT(error_100_hz / error_1_khz, kSecondOrderRatioMax);
}

// §III.C: "if F_L levels out, the output of the filter will continue to increase for a short
// time". For a ramp of slope s, Eq. 3 lags by exactly K_L s tau (the ramp's steady state of the
// recursion is y[k] = K_L (F_L[k] - s tau)); once the load is constant that lag is made up with
// the pole p, 95 % of it after ln(20)/(-ln p) samples, ~ ln(20) tau = 3.0 tau.
TEST(LoadGripFilterTest, KeepsRisingForAboutThreeTauAfterLoadLevelsOff) {
  const LoadGripFilterParams params;
  const double h = params.period_s;
  const double slope_N_per_s = 5.0;
  const int ramp_samples = static_cast<int>(10.0 * params.tau_s / h);  // long enough to settle
  const int hold_samples = static_cast<int>(20.0 * params.tau_s / h);
  std::vector<double> loads_N;
  for (int k = 0; k < ramp_samples; ++k) loads_N.push_back(slope_N_per_s * h * k);
  const double final_load_N = loads_N.back();
  for (int k = 0; k < hold_samples; ++k) loads_N.push_back(final_load_N);

  LoadGripFilter filter(unfloored(params));
  const auto grips = run(filter, loads_N);
  const std::size_t level_off = static_cast<std::size_t>(ramp_samples - 1);
  const double final_grip_N = params.K_L * final_load_N;
  const double rise_after_level_off_N = final_grip_N - grips[level_off];

  constexpr double kRampLagRelTol = 1e-3;  // residual start transient ~ exp(-10)
  const double ramp_lag_N = params.K_L * slope_N_per_s * params.tau_s;
  EXPECT_NEAR(rise_after_level_off_N, ramp_lag_N, kRampLagRelTol * ramp_lag_N);

  // Strictly rising for as long as there is anything left to make up.
  constexpr double kSettledN = 1e-9;
  std::size_t k = level_off;
  for (; k + 1 < grips.size() && final_grip_N - grips[k] > kSettledN; ++k) {
    ASSERT_GT(grips[k + 1], grips[k]) << "k = " << k;
  }
  EXPECT_LE(grips.back(), final_grip_N * (1.0 + kSteadyStateRelTol));  // no overshoot

  // How long it keeps rising noticeably: until 95 % of the rise is done.
  std::size_t k95 = level_off;
  while (final_grip_N - grips[k95] > 0.05 * rise_after_level_off_N) ++k95;
  const double t95_s = static_cast<double>(k95 - level_off) * h;
  EXPECT_NEAR(t95_s, std::log(20.0) * params.tau_s, h);
  EXPECT_GT(t95_s, 2.5 * params.tau_s);
  EXPECT_LT(t95_s, 3.5 * params.tau_s);
  RecordProperty("rise_after_level_off_N", std::to_string(rise_after_level_off_N));
  RecordProperty("t95_after_level_off_s", std::to_string(t95_s));
}

TEST(LoadGripFilterTest, StartsAtInitialGripAndMergesIntoEq3) {
  const LoadGripFilterParams params;
  LoadGripFilter filter(params);
  LoadGripFilter eq3(unfloored(params));
  // Pressing on the table (negative tared load), then the lift's rising load.
  std::vector<double> loads_N{0.0, -0.2, -0.1, 0.0};
  for (int k = 0; k < 60; ++k) loads_N.push_back(0.02 * k);
  const auto grips = run(filter, loads_N);
  const auto xs = run(eq3, loads_N);
  EXPECT_EQ(grips.front(), params.initial_grip_N);  // k = 0, F_L = 0
  bool merged = false;
  for (std::size_t k = 0; k < grips.size(); ++k) {
    EXPECT_EQ(grips[k], std::max(params.initial_grip_N, xs[k])) << "k = " << k;
    EXPECT_GE(grips[k], params.initial_grip_N);
    merged = merged || xs[k] > params.initial_grip_N;
  }
  EXPECT_TRUE(merged);
  EXPECT_GT(grips.back(), params.initial_grip_N);
}

TEST(LoadGripFilterTest, CeilingClampsOutputWithoutWindup) {
  LoadGripFilterParams params;
  params.grip_max_N = 1.0;
  LoadGripFilter filter(params);
  LoadGripFilter eq3(unfloored(LoadGripFilterParams{}));
  std::vector<double> loads_N(50, 2.0);
  loads_N.resize(100, 0.3);  // the load falls back
  const auto grips = run(filter, loads_N);
  const auto xs = run(eq3, loads_N);
  for (std::size_t k = 0; k < grips.size(); ++k) {
    EXPECT_EQ(grips[k], std::clamp(xs[k], params.initial_grip_N, params.grip_max_N));
  }
  EXPECT_EQ(*std::max_element(grips.begin(), grips.end()), params.grip_max_N);
  EXPECT_LT(grips.back(), params.grip_max_N);  // left the ceiling as soon as Eq. 3 did
}

TEST(LoadGripFilterTest, ResetIsBitIdentical) {
  LoadGripFilter filter(LoadGripFilterParams{});
  std::vector<double> loads_N;
  for (int k = 0; k < 300; ++k) loads_N.push_back(1.2 * std::sin(0.05 * k) + 0.01 * k);
  const auto first = run(filter, loads_N);
  filter.reset();
  EXPECT_EQ(filter.state().load_prev_N, 0.0);
  EXPECT_EQ(filter.state().filter_N, 0.0);
  const auto second = run(filter, loads_N);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(first[k], second[k]) << "k = " << k;
  LoadGripFilter fresh(LoadGripFilterParams{});
  EXPECT_EQ(run(fresh, loads_N), first);
}

/// The message of the std::invalid_argument thrown by constructing a filter from `params`.
std::string construction_error(const LoadGripFilterParams& params) {
  try {
    const LoadGripFilter filter(params);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return "";
}

TEST(LoadGripFilterTest, RejectsInvalidParametersNamingKeyValueAndRange) {
  LoadGripFilterParams p;
  p.K_L = -1.0;
  EXPECT_NE(construction_error(p).find("policy.K_L = -1: must be > 0"), std::string::npos);
  p = {};
  p.K_L = 0.0;
  EXPECT_NE(construction_error(p).find("policy.K_L = 0: must be > 0"), std::string::npos);
  p = {};
  p.tau_s = 0.0;
  EXPECT_NE(construction_error(p).find("policy.tau_s = 0: must be > 0"), std::string::npos);
  p = {};
  p.period_s = -0.01;
  EXPECT_NE(construction_error(p).find("policy.period_s = -0.01: must be > 0"), std::string::npos);
  p = {};
  p.initial_grip_N = -0.5;
  EXPECT_NE(construction_error(p).find("policy.initial_grip_N = -0.5: must be >= 0"),
            std::string::npos);
  p = {};
  p.grip_max_N = 0.0;
  EXPECT_NE(construction_error(p).find("policy.grip_max_N = 0: must be > 0"), std::string::npos);
  p = {};
  p.K_L = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(construction_error(p).find("policy.K_L = nan: must be finite and > 0"),
            std::string::npos);
  p = {};
  p.tau_s = kInf;
  EXPECT_NE(construction_error(p).find("policy.tau_s = inf: must be finite and > 0"),
            std::string::npos);
  p = {};
  p.period_s = 0.1;  // = 2 tau
  EXPECT_NE(construction_error(p).find("policy.period_s = 0.1: must be < 2 * policy.tau_s = 0.1"),
            std::string::npos);
  p = {};
  p.grip_max_N = 0.3;
  EXPECT_NE(
      construction_error(p).find("policy.grip_max_N = 0.3: must be >= policy.initial_grip_N = 0.5"),
      std::string::npos);
}

TEST(LoadGripFilterTest, ValidateReportsEveryBadField) {
  LoadGripFilterParams p;
  p.K_L = -1.0;
  p.tau_s = 0.0;
  p.initial_grip_N = -1.0;
  const auto errors = p.validate();
  ASSERT_EQ(errors.size(), 3U);
  EXPECT_NE(errors[0].find("policy.K_L"), std::string::npos);
  EXPECT_NE(errors[1].find("policy.tau_s"), std::string::npos);
  EXPECT_NE(errors[2].find("policy.initial_grip_N"), std::string::npos);
  const std::string message = construction_error(p);
  EXPECT_NE(message.find("load_grip_filter"), std::string::npos);
  for (const auto& error : errors) EXPECT_NE(message.find(error), std::string::npos);
  EXPECT_TRUE(LoadGripFilterParams{}.validate().empty());
}

}  // namespace
}  // namespace griplab::policies
