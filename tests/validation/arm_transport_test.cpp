// The arm's transport (experiments/arm_trajectory.h) through a whole pinch trial, against the
// Coulomb closed form. Carried sideways in the plane of the pads at peak acceleration a, each
// pad must hold m sqrt(g^2 + a^2) / 2 of tangential load, so the constant grip that holds is
// N >= m sqrt(g^2 + a^2) / (2 mu): 5 % above it the cube rides with the hand, 5 % below it
// (still above the static m g / (2 mu)) it slides while the arm accelerates.

#include "experiments/experiment.h"
#include "../experiments/test_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace griplab::experiments {
namespace {

constexpr double kG = 9.81;
constexpr double kMove_m = 0.1;   // along world y: in the pads' plane (they close along x_H)
constexpr double kMove_s = 0.4;

/// The peak acceleration of the minimum-jerk move: 10 / sqrt(3) L / T^2.
double peak_acceleration() { return 10.0 / std::sqrt(3.0) * kMove_m / (kMove_s * kMove_s); }

struct Carried {
  engine::Outcome outcome = engine::Outcome::invalid;
  double largest_slide_mm = 0.0;  ///< object against hand, during the transport
  double hand_error_mm = 0.0;     ///< hand against its commanded end point, in the hold
};

Carried carry(double margin) {
  const test::TempDir dir;
  const double factor = margin * std::sqrt(kG * kG + peak_acceleration() * peak_acceleration()) / kG;
  const auto file = dir.path() / "carry.toml";
  std::ofstream(file) << "[experiment]\nname = \"carry\"\n"
                      << "[object]\nshape = \"box\"\nsize_m = [0.05, 0.05, 0.05]\nmass_kg = 0.1\n"
                      << "mu = 0.5\nmu_table = 0.5\n"
                      << "[policy]\nname = \"open_loop\"\n"
                      << "[grip]\ncoulomb_factor = " << factor << "\n"
                      << "[protocol]\nhold_s = 0.5\ntrace_rate_Hz = 1000\n"
                      << "arm_waypoints = [" << kMove_s << ", 0, " << kMove_m << ", 0, 0, 0, 0]\n";
  const Experiment e(load_experiment(file, {}));
  Carried c;
  Eigen::Vector3d start_offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d hand_start = Eigen::Vector3d::Zero();
  bool started = false;
  const TrialRow row = e.run_traced(0, [&](const TraceSample& s) {
    if (std::strcmp(s.phase, "transport") == 0) {
      if (!started) {
        start_offset = s.object_p_W - s.hand_p_W;
        hand_start = s.hand_p_W;
        started = true;
      }
      c.largest_slide_mm = std::max(c.largest_slide_mm, 1e3 * ((s.object_p_W - s.hand_p_W) - start_offset).norm());
    }
    if (std::strcmp(s.phase, "hold") == 0 && started) {
      c.hand_error_mm = 1e3 * (s.hand_p_W - (hand_start + Eigen::Vector3d(0, kMove_m, 0))).norm();
    }
  });
  c.outcome = row.outcome;
  std::printf("[transport] grip %.2f x the carry's Coulomb minimum: largest slide %.4f mm, hand end error %.4f mm\n",
              margin, c.largest_slide_mm, c.hand_error_mm);
  return c;
}

TEST(ArmTransport, HoldsFivePercentAboveTheCoulombGripOfTheCarry) {
  const Carried c = carry(1.05);
  EXPECT_EQ(c.outcome, engine::Outcome::held);
  EXPECT_LT(c.largest_slide_mm, 0.1);
  EXPECT_LT(c.hand_error_mm, 0.1) << "the hand ends where the waypoint puts it";
}

TEST(ArmTransport, SlidesFivePercentBelowIt) {
  const Carried c = carry(0.95);
  EXPECT_GT(c.largest_slide_mm, 1.0);
}

}  // namespace
}  // namespace griplab::experiments
