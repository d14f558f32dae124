// The sensor channel models (engine/tactile_pad.h, engine/wrist_load_cell.h, sensor_spec.h):
// noise statistics, ranges (signed and unsigned), resolution, and the pad totals.

#include "engine/tactile_pad.h"
#include "engine/wrist_load_cell.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace griplab::engine {
namespace {

constexpr int kSamples = 100000;
constexpr double kStatTolerance = 0.03;  // sample statistics within 3 %

Wrench force_z(double f) {
  Wrench w;
  w.f_S.z() = f;
  return w;
}

TEST(SensorChannel, NoiseHasTheSpecifiedMeanAndStandardDeviation) {
  SensorSpec spec;
  spec.noise_std = 0.01;
  Rng rng(7);
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double v = measure_wrist(force_z(-1.0), Wrench{}, spec, spec, rng).wrench.f_S.z();
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / kSamples;
  const double sd = std::sqrt(sum2 / kSamples - mean * mean);
  EXPECT_NEAR(mean, -1.0, kStatTolerance * spec.noise_std);
  EXPECT_NEAR(sd, spec.noise_std, kStatTolerance * spec.noise_std);
}

TEST(SensorChannel, WristMagnitudeRangeKeepsTheSignOfARealLoad) {
  // A 0-30 N load cell (range_min = 0): a 1 N load (f_S.z = -1) reads -1, not 0.
  SensorSpec spec;
  spec.range_min = 0.0;
  spec.range_max = 30.0;
  Rng rng(1);
  EXPECT_EQ(measure_wrist(force_z(-1.0), Wrench{}, spec, spec, rng).load_N(), 1.0);
  EXPECT_EQ(measure_wrist(force_z(-40.0), Wrench{}, spec, spec, rng).load_N(), 30.0);
  EXPECT_EQ(measure_wrist(force_z(40.0), Wrench{}, spec, spec, rng).wrench.f_S.z(), 30.0);
  // A dead band: magnitudes below range_min read 0.
  spec.range_min = 0.1;
  EXPECT_EQ(measure_wrist(force_z(-0.05), Wrench{}, spec, spec, rng).load_N(), 0.0);
  EXPECT_EQ(measure_wrist(force_z(0.2), Wrench{}, spec, spec, rng).wrench.f_S.z(), 0.2);
}

TEST(SensorChannel, WristSpanRangeClampsToItsEnds) {
  SensorSpec spec;
  spec.range_min = -5.0;
  spec.range_max = 2.0;
  Rng rng(1);
  EXPECT_EQ(measure_wrist(force_z(-7.0), Wrench{}, spec, spec, rng).wrench.f_S.z(), -5.0);
  EXPECT_EQ(measure_wrist(force_z(3.0), Wrench{}, spec, spec, rng).wrench.f_S.z(), 2.0);
  EXPECT_EQ(measure_wrist(force_z(-1.5), Wrench{}, spec, spec, rng).wrench.f_S.z(), -1.5);
}

TEST(SensorChannel, TareIsSubtractedBeforeTheChannelModel) {
  SensorSpec spec;
  spec.range_min = 0.0;
  spec.range_max = 30.0;
  Rng rng(1);
  EXPECT_DOUBLE_EQ(measure_wrist(force_z(-6.0), force_z(-5.0), spec, spec, rng).load_N(), 1.0);
}

TEST(SensorChannel, ResolutionQuantizesToTheNearestStep) {
  SensorSpec spec;
  spec.resolution = 0.001;
  Rng rng(3);
  for (double v : {0.12345, -0.00049, 0.00051, 2.0}) {
    const double r = apply_signed_channel_model(v, spec, rng);
    EXPECT_NEAR(r, std::round(v / 0.001) * 0.001, 1e-15) << v;
    EXPECT_LE(std::abs(r - v), 0.5 * spec.resolution + 1e-15);
  }
}

TEST(TactilePad, NormalFloorSaturationAndShearRange) {
  SensorSpec spec;  // Flexiforce-like: 0.1-10 N
  spec.range_min = 0.1;
  spec.range_max = 10.0;
  Rng rng(5);
  PadTotals ideal;
  ideal.normal_N = 0.05;
  EXPECT_EQ(measure_pad(ideal, spec, rng).normal_N, 0.0);
  ideal.normal_N = 3.0;
  EXPECT_EQ(measure_pad(ideal, spec, rng).normal_N, 3.0);
  ideal.normal_N = 12.0;
  ideal.shear_P = {-11.0, 0.3};
  const PadTotals r = measure_pad(ideal, spec, rng);
  EXPECT_EQ(r.normal_N, 10.0);
  EXPECT_EQ(r.shear_P.x(), -10.0);
  EXPECT_EQ(r.shear_P.y(), 0.3);
}

TEST(TactilePad, NoiseOnTheNormalChannel) {
  SensorSpec spec;
  spec.range_min = 0.1;
  spec.range_max = 10.0;
  spec.noise_std = 0.02;
  Rng rng(11);
  PadTotals ideal;
  ideal.normal_N = 1.5;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double v = measure_pad(ideal, spec, rng).normal_N;
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / kSamples;
  EXPECT_NEAR(mean, 1.5, kStatTolerance * spec.noise_std);
  EXPECT_NEAR(std::sqrt(sum2 / kSamples - mean * mean), spec.noise_std,
              kStatTolerance * spec.noise_std);
}

TEST(TactilePad, TotalsAndCentreOfPressure) {
  // Two contacts pressing 1 N and 3 N at x = -0.01 and +0.01: centre of pressure at +0.005.
  std::vector<TactileContact> contacts(2);
  contacts[0].p_P = {-0.01, 0.002, 0.0};
  contacts[0].f_P = {0.1, -0.2, -1.0};
  contacts[1].p_P = {0.01, 0.002, 0.0};
  contacts[1].f_P = {-0.3, -0.4, -3.0};
  const PadTotals t = pad_totals(contacts);
  EXPECT_DOUBLE_EQ(t.normal_N, 4.0);
  EXPECT_DOUBLE_EQ(t.shear_P.x(), -0.2);
  EXPECT_DOUBLE_EQ(t.shear_P.y(), -0.6);
  EXPECT_NEAR(t.cop_P.x(), 0.005, 1e-15);
  EXPECT_NEAR(t.cop_P.y(), 0.002, 1e-15);
  EXPECT_EQ(pad_totals({}).cop_P, Eigen::Vector3d::Zero());
}

TEST(PadTotals, ContactNormalIsTheNormalForceWeightedMean) {
  std::vector<TactileContact> contacts(2);
  contacts[0].f_P = {0.0, 0.0, -1.0};
  contacts[0].n_P = Eigen::Vector3d(0.6, 0.0, -0.8);
  contacts[1].f_P = {0.0, 0.0, -3.0};
  contacts[1].n_P = Eigen::Vector3d(0.0, 0.0, -1.0);
  const Eigen::Vector3d expected = Eigen::Vector3d(0.6, 0.0, -0.8 - 3.0).normalized();
  EXPECT_LT((pad_totals(contacts).n_P - expected).norm(), 1e-15);
  EXPECT_EQ(pad_totals({}).n_P, Eigen::Vector3d(0.0, 0.0, -1.0)) << "unloaded: the pad's face";
}

}  // namespace
}  // namespace griplab::engine
