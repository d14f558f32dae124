#pragma once
// Statistics of a sweep's results: binomial success rates with confidence intervals, and
// streaming summaries of continuous metrics.
//
// Wilson score interval for k successes in n trials, p = k/n, z = 1.959963984540054 (95 %):
//
//   centre    = (p + z^2 / (2n)) / (1 + z^2 / n)
//   half      = z / (1 + z^2 / n) * sqrt(p (1 - p) / n + z^2 / (4 n^2))
//   [lo, hi]  = [centre - half, centre + half], clamped to [0, 1]
//
// Difference of two independent proportions d = p1 - p2, 95 % interval by Newcombe's hybrid
// score method (Newcombe 1998, "method 10"), from the Wilson intervals (l1, u1) and (l2, u2):
//
//   lo = d - sqrt((p1 - l1)^2 + (u2 - p2)^2)
//   hi = d + sqrt((u1 - p1)^2 + (p2 - l2)^2)

#include <cstdint>
#include <limits>
#include <vector>

namespace griplab::experiments {

/// Two-sided 95 % standard normal quantile.
inline constexpr double kZ95 = 1.959963984540054;

/// A closed interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// Wilson score interval for `successes` of `trials` at quantile `z`.
/// With no trials nothing is known and the interval is [0, 1].
/// Throws std::invalid_argument if successes > trials.
[[nodiscard]] Interval wilson_interval(std::uint64_t successes, std::uint64_t trials,
                                       double z = kZ95);

/// p1 - p2 with its interval (see the header comment).
struct ProportionDifference {
  double difference = 0.0;  ///< p1 - p2; NaN when either proportion has no trials
  Interval ci;              ///< [-1, 1] when either proportion has no trials
};

/// Difference of the proportions k1/n1 and k2/n2 by Newcombe's hybrid score method.
/// Throws std::invalid_argument if k1 > n1 or k2 > n2.
[[nodiscard]] ProportionDifference proportion_difference(std::uint64_t k1, std::uint64_t n1,
                                                         std::uint64_t k2, std::uint64_t n2,
                                                         double z = kZ95);

/// The median of `values` (the mean of the middle two for an even count); NaN when empty.
[[nodiscard]] double median(std::vector<double> values);

/// Count, mean, standard deviation, minimum and maximum of a stream of values in O(1) memory.
/// Mean and variance use Welford's update, which stays accurate for long streams:
///   delta = x - mean;  mean += delta / n;  m2 += delta * (x - mean).
/// std() is the sample standard deviation sqrt(m2 / (n - 1)), 0 for a single value.
/// With no values, or once a NaN has been added, mean/std/min/max are NaN.
class RunningStats final {
 public:
  void add(double value);

  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] double mean() const;
  [[nodiscard]] double std() const;
  [[nodiscard]] double min() const;
  [[nodiscard]] double max() const;

 private:
  std::uint64_t count_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;  ///< sum of squared deviations from the running mean
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace griplab::experiments
