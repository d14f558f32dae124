#include "experiments/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace griplab::experiments {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require_proportion(std::uint64_t successes, std::uint64_t trials) {
  if (successes > trials) {
    throw std::invalid_argument("proportion: " + std::to_string(successes) + " successes in " +
                                std::to_string(trials) + " trials");
  }
}

double rate(std::uint64_t successes, std::uint64_t trials) {
  return static_cast<double>(successes) / static_cast<double>(trials);
}

}  // namespace

Interval wilson_interval(std::uint64_t successes, std::uint64_t trials, double z) {
  require_proportion(successes, trials);
  if (trials == 0) return {0.0, 1.0};
  const double n = static_cast<double>(trials);
  const double p = rate(successes, trials);
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

ProportionDifference proportion_difference(std::uint64_t k1, std::uint64_t n1, std::uint64_t k2,
                                           std::uint64_t n2, double z) {
  require_proportion(k1, n1);
  require_proportion(k2, n2);
  if (n1 == 0 || n2 == 0) return {kNaN, {-1.0, 1.0}};
  const double p1 = rate(k1, n1);
  const double p2 = rate(k2, n2);
  const Interval w1 = wilson_interval(k1, n1, z);
  const Interval w2 = wilson_interval(k2, n2, z);
  const double d = p1 - p2;
  const double below = std::hypot(p1 - w1.lo, w2.hi - p2);
  const double above = std::hypot(w1.hi - p1, p2 - w2.lo);
  return {d, {std::max(-1.0, d - below), std::min(1.0, d + above)}};
}

void RunningStats::add(double value) {
  ++count_;
  const double delta = value - mean_;
  mean_ += delta / static_cast<double>(count_);
  m2_ += delta * (value - mean_);
  // std::min/max would drop a NaN silently depending on argument order; keep it visible.
  if (std::isnan(value)) {
    min_ = max_ = kNaN;
  } else if (!std::isnan(min_)) {
    min_ = std::min(min_, value);
    max_ = std::max(max_, value);
  }
}

double RunningStats::mean() const { return count_ == 0 ? kNaN : mean_; }

double RunningStats::std() const {
  if (count_ == 0) return kNaN;
  if (count_ == 1) return std::isnan(mean_) ? kNaN : 0.0;
  return std::sqrt(m2_ / static_cast<double>(count_ - 1));
}

double RunningStats::min() const { return count_ == 0 ? kNaN : min_; }
double RunningStats::max() const { return count_ == 0 ? kNaN : max_; }

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = values.size();
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n / 2), values.end());
  const double upper = values[n / 2];
  if (n % 2 == 1) return upper;
  return 0.5 * (*std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n / 2)) + upper);
}

}  // namespace griplab::experiments
