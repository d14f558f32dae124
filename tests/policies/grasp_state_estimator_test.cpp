// TacDexGrasp's friction and load estimates (policies/grasp_state_estimator.h, Eq. 5) and their
// sliding windows, against hand-computed values.

#include "policies/grasp_state_estimator.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace griplab::policies {
namespace {

constexpr double kTight = 1e-14;

MeasuredContact contact(double normal_N, double tangential_N, const Eigen::Vector3d& f_W) {
  return {normal_N, Eigen::Vector2d(tangential_N, 0.0), f_W};
}

TEST(GraspStateEstimator, StartsFromTheInitialValues) {
  GraspStateEstimatorSettings s;
  s.mu_init = 0.7;
  s.G_init_N = 0.4;
  const GraspStateEstimator e(s);
  EXPECT_EQ(e.mu(), 0.7);
  EXPECT_EQ(e.G_W(), Eigen::Vector3d(0.0, 0.0, 0.4));
}

TEST(GraspStateEstimator, IsEquationFiveWithWindowsOfOne) {
  GraspStateEstimatorSettings s;
  s.mu_window = s.G_window = 1;
  GraspStateEstimator e(s);
  const std::vector<MeasuredContact> two{contact(2.0, 0.6, {1.0, 0.0, 0.5}), contact(1.0, 0.5, {-1.0, 0.1, 0.7})};
  const double a = 2.0, g = s.gravity_m_s2;
  e.update(two, a);
  EXPECT_NEAR(e.mu(), 0.5, kTight) << "the larger of 0.6/2 and 0.5/1";
  EXPECT_LT((e.G_W() - g / (g + a) * Eigen::Vector3d(0.0, 0.1, 1.2)).norm(), kTight);
}

TEST(GraspStateEstimator, MuIsTheMaximumAndGTheMeanOfTheirWindows) {
  GraspStateEstimatorSettings s;
  s.mu_window = 3;
  s.G_window = 4;
  s.mu_min = 0.01;
  GraspStateEstimator e(s);
  const std::vector<double> ratios{0.3, 0.9, 0.4, 0.2, 0.1, 0.05};
  const std::vector<double> loads{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  // The windows start full of mu_init = 0.5 and G_init = 0.5 N.
  const std::vector<double> mu_expected{0.5, 0.9, 0.9, 0.9, 0.4, 0.2};
  const std::vector<double> G_expected{(1.0 + 1.5) / 4, (3.0 + 1.0) / 4, (6.0 + 0.5) / 4, 2.5, 3.5, 4.5};
  for (size_t k = 0; k < ratios.size(); ++k) {
    const std::vector<MeasuredContact> one{contact(1.0, ratios[k], {0.0, 0.0, loads[k]})};
    e.update(one, 0.0);
    EXPECT_NEAR(e.mu(), mu_expected[k], kTight) << "sample " << k;
    EXPECT_NEAR(e.G_W().z(), G_expected[k], kTight) << "sample " << k;
  }
}

TEST(GraspStateEstimator, MuHasAFloorAndAStepWithoutContactRepeatsTheLastEstimate) {
  GraspStateEstimatorSettings s;
  s.mu_window = s.G_window = 2;
  s.mu_min = 0.25;
  GraspStateEstimator e(s);
  const std::vector<MeasuredContact> no_shear{contact(1.0, 0.0, {0.0, 0.0, 0.8})};
  e.update(no_shear, 0.0);
  e.update(no_shear, 0.0);
  EXPECT_EQ(e.mu(), 0.25) << "no tangential load says nothing about friction";
  EXPECT_NEAR(e.G_W().z(), 0.8, kTight) << "the initial values have left the window";
  e.update({}, 0.0);
  EXPECT_NEAR(e.G_W().z(), 0.8, kTight);
}

TEST(GraspStateEstimator, LightTouchesDoNotEnterMuAndMuHasACeiling) {
  GraspStateEstimatorSettings s;
  s.mu_window = s.G_window = 1;
  s.ratio_min_normal_N = 0.1;
  s.mu_max = 1.5;
  GraspStateEstimator e(s);
  // A 0.03 N touch reading 0.1 N of shear (noise) and a firm contact at ratio 0.4.
  const std::vector<MeasuredContact> touch_and_grip{contact(0.03, 0.1, {0.0, 0.0, 0.1}), contact(1.0, 0.4, {0.0, 0.0, 0.4})};
  e.update(touch_and_grip, 0.0);
  EXPECT_NEAR(e.mu(), 0.4, kTight);
  EXPECT_NEAR(e.G_W().z(), 0.5, kTight) << "the light touch still carries load";
  const std::vector<MeasuredContact> sticky{contact(1.0, 3.0, {0.0, 0.0, 3.0})};
  e.update(sticky, 0.0);
  EXPECT_EQ(e.mu(), 1.5);
}

TEST(GraspStateEstimator, ResetReturnsToTheStartBitForBit) {
  GraspStateEstimator e(GraspStateEstimatorSettings{});
  const GraspStateEstimator fresh(GraspStateEstimatorSettings{});
  const std::vector<MeasuredContact> one{contact(1.0, 0.9, {0.0, 0.3, 2.0})};
  for (int k = 0; k < 50; ++k) e.update(one, 1.0);
  e.reset();
  EXPECT_EQ(e.mu(), fresh.mu());
  EXPECT_EQ(e.G_W(), fresh.G_W());
  GraspStateEstimator again(GraspStateEstimatorSettings{});
  e.update(one, 0.5);
  again.update(one, 0.5);
  EXPECT_EQ(e.G_W(), again.G_W());
}

TEST(GraspStateEstimator, RefusesBadSettings) {
  GraspStateEstimatorSettings no_window;
  no_window.mu_window = 0;
  EXPECT_THROW(GraspStateEstimator{no_window}, std::invalid_argument);
  GraspStateEstimatorSettings low_init;
  low_init.mu_init = 0.1;
  low_init.mu_min = 0.2;
  EXPECT_THROW(GraspStateEstimator{low_init}, std::invalid_argument);
}

}  // namespace
}  // namespace griplab::policies
