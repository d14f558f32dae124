// engine/random.h: the distributions' moments and bounds over 1e5 draws, and determinism.

#include "engine/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace griplab::engine {
namespace {

constexpr int kDraws = 100000;

struct Moments {
  double mean = 0.0;
  double sd = 0.0;
  double min = 1e300;
  double max = -1e300;
};

template <class Draw>
Moments moments(Draw&& draw) {
  Moments m;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double v = draw();
    sum += v;
    sum2 += v * v;
    m.min = std::min(m.min, v);
    m.max = std::max(m.max, v);
  }
  m.mean = sum / kDraws;
  m.sd = std::sqrt(sum2 / kDraws - m.mean * m.mean);
  return m;
}

/// Four standard errors of a sample mean of kDraws values with standard deviation `sd`.
double mean_tolerance(double sd) { return 4.0 * sd / std::sqrt(static_cast<double>(kDraws)); }

TEST(Rng, Uniform01MomentsAndBounds) {
  Rng rng(1);
  const Moments m = moments([&] { return rng.uniform01(); });
  EXPECT_NEAR(m.mean, 0.5, mean_tolerance(std::sqrt(1.0 / 12.0)));
  EXPECT_NEAR(m.sd, std::sqrt(1.0 / 12.0), 0.01 * std::sqrt(1.0 / 12.0));
  EXPECT_GE(m.min, 0.0);
  EXPECT_LT(m.max, 1.0);
}

TEST(Rng, UniformOnAnIntervalMomentsAndBounds) {
  Rng rng(2);
  const double lo = -3.0;
  const double hi = 5.0;
  const Moments m = moments([&] { return rng.uniform(lo, hi); });
  const double sd = (hi - lo) / std::sqrt(12.0);
  EXPECT_NEAR(m.mean, 0.5 * (lo + hi), mean_tolerance(sd));
  EXPECT_NEAR(m.sd, sd, 0.01 * sd);
  EXPECT_GE(m.min, lo);
  EXPECT_LT(m.max, hi);
}

TEST(Rng, NormalMomentsAndTails) {
  Rng rng(3);
  const Moments m = moments([&] { return rng.normal(2.0, 0.5); });
  EXPECT_NEAR(m.mean, 2.0, mean_tolerance(0.5));
  EXPECT_NEAR(m.sd, 0.5, 0.01 * 0.5);
  // Tails: P(|z| > 3) = 0.27 %; in 1e5 draws the extremes lie beyond 3.5 sigma.
  EXPECT_LT(m.min, 2.0 - 3.5 * 0.5);
  EXPECT_GT(m.max, 2.0 + 3.5 * 0.5);
  Rng rng0(4);
  EXPECT_EQ(rng0.normal(1.25, 0.0), 1.25);  // zero sigma: the mean exactly
}

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(42);
  Rng b(42);
  Rng c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    differs = differs || x != c.next_u64();
  }
  EXPECT_TRUE(differs);
}

TEST(TrialSeed, IsTheDocumentedHash) {
  EXPECT_EQ(trial_seed(7, 3), splitmix64(7 ^ splitmix64(3)));
  EXPECT_NE(trial_seed(7, 3), trial_seed(7, 4));
  EXPECT_NE(trial_seed(7, 3), trial_seed(8, 3));
}

}  // namespace
}  // namespace griplab::engine
