// experiments/critical_mu.toml (SPEC §5, §7): with the Coulomb cone a constant grip of
// factor x m g / (2 mu) slips for every factor <= 0.99 and holds for every factor >= 1.01,
// on the file's grid and for random (mu, mass) in [0.2, 1.5] x [0.02, 0.5] kg via --set.
// A fast lift adds the hand's acceleration to the load: the boundary moves to 1 + a_max / g.

#include "engine/random.h"
#include "experiments/experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <future>

namespace griplab::experiments {
namespace {

const std::filesystem::path kFile = std::filesystem::path(GRIPLAB_SOURCE_DIR) / "experiments" /
                                    "critical_mu.toml";

double factor_of(const TrialRow& row) {
  for (const ParameterValue& p : row.parameters) {
    if (p.key == "grip.coulomb_factor") return p.number;
  }
  return 1.0;
}

/// Runs every trial of `e` on two threads.
std::vector<TrialRow> run_all(const Experiment& e) {
  std::vector<TrialRow> rows(e.trial_count());
  const auto half = [&](std::uint64_t first) {
    for (std::uint64_t i = first; i < e.trial_count(); i += 2) rows[i] = e.run(i);
  };
  auto other = std::async(std::launch::async, half, 1);
  half(0);
  other.get();
  return rows;
}

void expect_coulomb_boundary(const std::vector<TrialRow>& rows) {
  for (const TrialRow& row : rows) {
    const double f = factor_of(row);
    SCOPED_TRACE(testing::Message() << "trial " << row.trial << " factor " << f);
    ASSERT_TRUE(row.metrics.invalid_reason.empty()) << row.metrics.invalid_reason;
    if (f <= 0.99) {
      EXPECT_EQ(row.outcome, engine::Outcome::slipped);
    }
    if (f >= 1.01) {
      EXPECT_EQ(row.outcome, engine::Outcome::held);
    }
  }
}

TEST(CriticalMu, FileGridSlipsBelowAndHoldsAboveCoulomb) {
  const Experiment e(load_experiment(kFile, {}));
  ASSERT_EQ(e.trial_count(), 30u);
  expect_coulomb_boundary(run_all(e));
}

TEST(CriticalMu, RandomFrictionAndMassViaSet) {
  engine::Rng rng(20261214);
  for (int i = 0; i < 3; ++i) {
    const double mu = rng.uniform(0.2, 1.5);
    const double mass = rng.uniform(0.02, 0.5);
    const Experiment e(load_experiment(
        kFile, {"object.mu=" + std::to_string(mu), "object.mass_kg=" + std::to_string(mass),
                "grip.coulomb_factor=[0.99, 1.01]"}));
    SCOPED_TRACE(testing::Message() << "mu " << mu << ", mass " << mass << " kg");
    expect_coulomb_boundary(run_all(e));
  }
}

TEST(CriticalMu, FastLiftMovesTheBoundaryByTheLiftAcceleration) {
  // The cosine lift of height h in T, z(t) = h/2 (1 - cos(pi t / T)), peaks at
  // a_max = (pi / T)^2 h / 2: for 50 mm in 0.5 s, 0.987 m/s^2 = 0.1006 g. The object then
  // needs m (g + a_max) / (2 mu): at factor 1.08 it slides on the pads through the peak
  // (measured: 1.8-1.9 mm, then it catches, inside the half-pad limit, so the trial counts as
  // held), at 1.12 it rises with the hand.
  constexpr double kSlidThroughPeak_mm = 1.0;
  constexpr double kNoSlide_mm = 0.05;
  const double lift_s = 0.5;
  const double a_max = std::pow(3.141592653589793 / lift_s, 2) * 0.05 / 2.0;
  const double boundary = 1.0 + a_max / 9.81;
  ASSERT_NEAR(boundary, 1.1006, 1e-4);
  const Experiment e(load_experiment(
      kFile, {"protocol.lift_s=0.5", "protocol.hold_s=0.2", "grip.coulomb_factor=[1.08, 1.12]",
              "object.mu=[0.3, 1.0]", "object.mass_kg=[0.05, 0.2]"}));
  for (const TrialRow& row : run_all(e)) {
    const double f = factor_of(row);
    SCOPED_TRACE(testing::Message() << "trial " << row.trial << " factor " << f);
    ASSERT_TRUE(row.metrics.invalid_reason.empty()) << row.metrics.invalid_reason;
    if (f < boundary) {
      EXPECT_GT(row.metrics.slip_mm, kSlidThroughPeak_mm);
    } else {
      EXPECT_LT(row.metrics.slip_mm, kNoSlide_mm);
      EXPECT_GT(row.metrics.lift_mm, 50.0 - kNoSlide_mm);
      EXPECT_EQ(row.outcome, engine::Outcome::held);
    }
  }
}

}  // namespace
}  // namespace griplab::experiments
