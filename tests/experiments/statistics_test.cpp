#include "experiments/statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace griplab::experiments {
namespace {

constexpr double kExact = 1e-12;  // closed-form values, computed the same way up to rounding

/// The Wilson bounds written out directly from the textbook formula
///   (k + z^2/2 -+ z sqrt(k (n - k) / n + z^2 / 4)) / (n + z^2).
Interval wilson_closed_form(double k, double n) {
  const double z = kZ95;
  const double root = z * std::sqrt(k * (n - k) / n + z * z / 4.0);
  return {(k + z * z / 2.0 - root) / (n + z * z), (k + z * z / 2.0 + root) / (n + z * z)};
}

TEST(WilsonInterval, MatchesClosedFormForTenTrials) {
  for (const std::uint64_t k : {0u, 1u, 5u, 9u, 10u}) {
    const Interval got = wilson_interval(k, 10);
    const Interval want = wilson_closed_form(static_cast<double>(k), 10.0);
    EXPECT_NEAR(got.lo, std::max(0.0, want.lo), kExact) << "k=" << k;
    EXPECT_NEAR(got.hi, std::min(1.0, want.hi), kExact) << "k=" << k;
  }
}

TEST(WilsonInterval, HandValuesForTenTrials) {
  // k = 0: [0, z^2 / (n + z^2)]; k = n: [n / (n + z^2), 1]; k = n/2 symmetric about 1/2.
  const double z2 = kZ95 * kZ95;
  const Interval none = wilson_interval(0, 10);
  EXPECT_NEAR(none.lo, 0.0, kExact);
  EXPECT_NEAR(none.hi, z2 / (10.0 + z2), kExact);
  const Interval all = wilson_interval(10, 10);
  EXPECT_NEAR(all.lo, 10.0 / (10.0 + z2), kExact);
  EXPECT_NEAR(all.hi, 1.0, kExact);
  const Interval half = wilson_interval(5, 10);
  EXPECT_NEAR(half.lo + half.hi, 1.0, kExact);
  const double half_width = kZ95 * std::sqrt(2.5 + z2 / 4.0) / (10.0 + z2);
  EXPECT_NEAR(half.hi - 0.5, half_width, kExact);
  // The published value for 5/10 at 95 %: [0.2366, 0.7634].
  EXPECT_NEAR(half.lo, 0.2366, 5e-5);
  EXPECT_NEAR(half.hi, 0.7634, 5e-5);
}

TEST(WilsonInterval, EdgeCases) {
  const Interval empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.lo, 0.0);
  EXPECT_EQ(empty.hi, 1.0);
  EXPECT_THROW((void)wilson_interval(3, 2), std::invalid_argument);
  const Interval large = wilson_interval(500000, 1000000);
  EXPECT_NEAR(large.hi - large.lo, 2.0 * kZ95 * 0.5 / 1000.0, 1e-8);
}

TEST(ProportionDifference, MatchesNewcombeHybridScoreFormula) {
  const std::uint64_t k1 = 7, n1 = 10, k2 = 3, n2 = 12;
  const Interval w1 = wilson_interval(k1, n1);
  const Interval w2 = wilson_interval(k2, n2);
  const double p1 = 0.7, p2 = 0.25;
  const ProportionDifference d = proportion_difference(k1, n1, k2, n2);
  EXPECT_NEAR(d.difference, p1 - p2, kExact);
  EXPECT_NEAR(d.ci.lo, p1 - p2 - std::sqrt((p1 - w1.lo) * (p1 - w1.lo) + (w2.hi - p2) * (w2.hi - p2)), kExact);
  EXPECT_NEAR(d.ci.hi, p1 - p2 + std::sqrt((w1.hi - p1) * (w1.hi - p1) + (p2 - w2.lo) * (p2 - w2.lo)), kExact);
}

TEST(ProportionDifference, NewcombePublishedExample) {
  // Newcombe (1998), Stat. Med. 17:873, example (a): 56/70 vs 48/80, method 10: 0.0524 to 0.3339.
  const ProportionDifference d = proportion_difference(56, 70, 48, 80);
  EXPECT_NEAR(d.difference, 0.2, kExact);
  EXPECT_NEAR(d.ci.lo, 0.0524, 5e-5);
  EXPECT_NEAR(d.ci.hi, 0.3339, 5e-5);
}

TEST(ProportionDifference, EdgeCases) {
  const ProportionDifference none = proportion_difference(0, 0, 3, 5);
  EXPECT_TRUE(std::isnan(none.difference));
  EXPECT_EQ(none.ci.lo, -1.0);
  EXPECT_EQ(none.ci.hi, 1.0);
  const ProportionDifference same = proportion_difference(10, 10, 0, 10);
  EXPECT_NEAR(same.difference, 1.0, kExact);
  EXPECT_LE(same.ci.hi, 1.0);
  EXPECT_GT(same.ci.lo, 0.5);
  EXPECT_THROW((void)proportion_difference(2, 1, 0, 1), std::invalid_argument);
}

TEST(RunningStats, MatchesTwoPassFormulas) {
  std::mt19937_64 generator(3);
  std::normal_distribution<double> normal(1e6, 0.5);  // large offset: naive sums lose digits
  std::vector<double> values(10000);
  RunningStats stats;
  for (double& v : values) {
    v = normal(generator);
    stats.add(v);
  }
  // Two-pass reference in extended precision.
  long double sum = 0.0L;
  for (const double v : values) sum += v;
  const long double mean = sum / static_cast<long double>(values.size());
  long double squares = 0.0L;
  for (const double v : values) squares += (v - mean) * (v - mean);
  const long double sample_std = std::sqrt(squares / static_cast<long double>(values.size() - 1));
  constexpr double kWelfordTolerance = 1e-14;  // relative, for 1e4 values near 1e6
  EXPECT_EQ(stats.count(), values.size());
  EXPECT_NEAR(stats.mean(), static_cast<double>(mean), kWelfordTolerance * 1e6);
  EXPECT_NEAR(stats.std(), static_cast<double>(sample_std), 1e-9);
  EXPECT_EQ(stats.min(), *std::min_element(values.begin(), values.end()));
  EXPECT_EQ(stats.max(), *std::max_element(values.begin(), values.end()));
}

TEST(RunningStats, SmallCases) {
  RunningStats empty;
  EXPECT_TRUE(std::isnan(empty.mean()));
  EXPECT_TRUE(std::isnan(empty.std()));
  EXPECT_TRUE(std::isnan(empty.min()));
  RunningStats one;
  one.add(2.5);
  EXPECT_EQ(one.mean(), 2.5);
  EXPECT_EQ(one.std(), 0.0);
  RunningStats two;
  two.add(1.0);
  two.add(3.0);
  EXPECT_EQ(two.mean(), 2.0);
  EXPECT_NEAR(two.std(), std::sqrt(2.0), kExact);
  EXPECT_EQ(two.min(), 1.0);
  EXPECT_EQ(two.max(), 3.0);
  two.add(std::nan(""));
  EXPECT_TRUE(std::isnan(two.mean()));
  EXPECT_TRUE(std::isnan(two.max()));
}

}  // namespace
}  // namespace griplab::experiments

namespace griplab::experiments {
namespace {

TEST(Median, OddEvenAndEmpty) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
}

}  // namespace
}  // namespace griplab::experiments
