// The trial loop (experiments/pinch_trial.cpp) seen through its 1 kHz trace: the wrist is
// tared on the open hand, sensors sample and hold at their own rates, the damage metric is
// the pad force averaged over object.damage_window_s, and a pour adds its mass to the load.

#include "experiments/experiment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

namespace griplab::experiments {
namespace {

const std::filesystem::path kExperiments = std::filesystem::path(GRIPLAB_SOURCE_DIR) / "experiments";

std::vector<TraceSample> trace_of(const Experiment& e, std::uint64_t trial, TrialRow* row) {
  std::vector<TraceSample> samples;
  *row = e.run_traced(trial, [&](const TraceSample& s) { samples.push_back(s); });
  return samples;
}

// The smoke file's muffin at K_L = 1.3 (trial 1), noise-free sensors at their default rates
// (wrist 100 Hz, pads 50 Hz), traced at every 1 ms step.
TEST(TrialLoop, TaresOnTheOpenHandAndSamplesAndHolds) {
  const Experiment e(load_experiment(kExperiments / "smoke.toml", {"protocol.trace_rate_Hz=1000"}));
  TrialRow row;
  const std::vector<TraceSample> s = trace_of(e, 1, &row);
  ASSERT_GT(s.size(), 1000u);
  ASSERT_EQ(row.outcome, engine::Outcome::held);
  for (const TraceSample& x : s) {
    if (std::strcmp(x.phase, "settle") == 0) {
      EXPECT_EQ(x.load_N, 0.0) << "t = " << x.t_s;
    }
  }
  // Sample i was taken in step i: a measured value can change only in steps that sample.
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i].pad_normal_N[0] != s[i - 1].pad_normal_N[0]) {
      EXPECT_EQ(i % 20, 0u) << i;
    }
    if (s[i].load_N != s[i - 1].load_N) {
      EXPECT_EQ(i % 10, 0u) << i;
    }
  }
  // Held, the tared wrist reads the muffin's weight (drawn within 5 % of 0.175 kg).
  EXPECT_NEAR(s.back().load_N, 0.175 * 9.81, 0.06 * 0.175 * 9.81);
}

TEST(TrialLoop, PeakContactIsTheLargestWindowMeanOfThePadForce) {
  const Experiment e(load_experiment(kExperiments / "smoke.toml", {"protocol.trace_rate_Hz=1000"}));
  TrialRow row;
  const std::vector<TraceSample> s = trace_of(e, 2, &row);  // muffin, K_L = 3.0: crushed
  ASSERT_EQ(row.outcome, engine::Outcome::damaged);
  const std::size_t window = 20;  // object.damage_window_s = 20 ms at 1 ms steps
  double peak = 0.0;
  for (int pad = 0; pad < 2; ++pad) {
    double sum = 0.0;  // the window starts full of zeros
    for (std::size_t i = 0; i < s.size(); ++i) {
      sum += s[i].ideal_pad_normal_N[pad] - (i >= window ? s[i - window].ideal_pad_normal_N[pad] : 0.0);
      peak = std::max(peak, sum / static_cast<double>(window));
    }
  }
  EXPECT_NEAR(row.metrics.peak_contact_N, peak, 1e-9 * peak);
  // A single step's force is not a crush: the peak instantaneous force is higher.
  double instant = 0.0;
  for (const TraceSample& x : s) instant = std::max({instant, x.ideal_pad_normal_N[0], x.ideal_pad_normal_N[1]});
  EXPECT_GE(instant, peak);
}

// cup_fill, the filter from 0.5 N (trial 0): 75 mL poured into the 10 g cup from 1.5 s into
// the hold for 1 s; at the end of the hold the wrist carries (0.010 + 0.075) kg x g.
TEST(TrialLoop, PourAddsItsMassToTheWristLoad) {
  const Experiment e(load_experiment(kExperiments / "cup_fill.toml", {"protocol.trace_rate_Hz=1000"}));
  TrialRow row;
  const std::vector<TraceSample> s = trace_of(e, 0, &row);
  ASSERT_EQ(row.outcome, engine::Outcome::held);
  const double cup_kg = e.resolve(0).inputs.scene.object.mass_kg;
  double before = 0.0;
  double after = 0.0;
  int n_before = 0;
  int n_after = 0;
  double hold_start = -1.0;
  for (const TraceSample& x : s) {
    if (std::strcmp(x.phase, "hold") != 0) continue;
    if (hold_start < 0.0) hold_start = x.t_s;
    const double t = x.t_s - hold_start;
    if (t > 1.0 && t < 1.5) {  // settled, before the pour
      before += x.load_N;
      ++n_before;
    }
    if (t > 3.5) {  // a second after it
      after += x.load_N;
      ++n_after;
    }
  }
  ASSERT_GT(n_before, 100);
  ASSERT_GT(n_after, 100);
  EXPECT_NEAR(before / n_before, cup_kg * 9.81, 0.02 * cup_kg * 9.81 + 0.003);
  EXPECT_NEAR(after / n_after, (cup_kg + 0.075) * 9.81, 0.02 * (cup_kg + 0.075) * 9.81);
}

}  // namespace
}  // namespace griplab::experiments
