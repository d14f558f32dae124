// experiments/leap_static_hold.toml, run whole: every trial holds the cube, its fingertip
// forces sum to m g within 2 % and every fingertip contact lies in its Coulomb cone
// (experiments/hold_checks.h). The posture-controlled grasp does not depend on mu, so the
// tangential-to-normal ratio of a mass is the same at every mu: the cone ratio scales as 1/mu.

#include "experiments/experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <map>

namespace griplab::experiments {
namespace {

constexpr double kForceSumTolerance = 0.02;
constexpr double kConeSlack = 1e-6;
constexpr double kStillRotation_deg = 1.0;  // a held cube turns 0.19-0.37 deg as the load comes on
constexpr double kSameRatioTolerance = 0.05;  // relative spread of mu x cone ratio per mass

TEST(LeapStaticHold, FingertipForcesCarryTheWeightInsideTheirCones) {
  const auto file = std::filesystem::path(GRIPLAB_SOURCE_DIR) / "experiments/leap_static_hold.toml";
  const Experiment e(load_experiment(file, {}));
  std::vector<std::string> keys = kHoldCheckKeys;
  keys.push_back(kGraspRotationKey);
  ASSERT_EQ(e.measure_keys(), keys);
  std::map<double, std::vector<double>> friction_ratio;  // mass -> mu x cone ratio
  for (std::uint64_t trial = 0; trial < e.trial_count(); ++trial) {
    const TrialRow row = e.run(trial);
    const ResolvedTrial r = e.resolve(trial);
    const double mass = r.inputs.scene.object.mass_kg;
    const double mu = r.inputs.scene.object.mu;
    ASSERT_EQ(row.outcome, engine::Outcome::held) << "trial " << trial;
    ASSERT_EQ(row.metrics.measures.size(), 3u);
    const double balance = row.metrics.measures[0];
    const double cone = row.metrics.measures[1];
    std::printf("[static hold] m = %.3f kg, mu = %.1f: force balance %.2e, cone ratio %.3f\n", mass, mu,
                balance, cone);
    EXPECT_LT(balance, kForceSumTolerance) << "trial " << trial;
    EXPECT_LE(cone, 1.0 + kConeSlack) << "trial " << trial;
    EXPECT_LT(row.metrics.measures[2], kStillRotation_deg) << "trial " << trial << ": turned in the grasp";
    friction_ratio[mass].push_back(mu * cone);
  }
  for (const auto& [mass, ratios] : friction_ratio) {
    const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
    EXPECT_LT(*hi - *lo, kSameRatioTolerance * *hi) << "mass " << mass;
  }
}

}  // namespace
}  // namespace griplab::experiments
