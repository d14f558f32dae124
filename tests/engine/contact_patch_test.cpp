// engine/contact_patch.h against closed forms: the mean distance from the centre of
// uniform-pressure patches, and the Hertz contact radius.

#include "engine/contact_patch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace griplab::engine {
namespace {

constexpr double kExact = 1e-12;

std::vector<Eigen::Vector2d> square(double side) {
  const double h = 0.5 * side;
  return {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
}

TEST(UniformPatchTwistArm, SquareAboutItsCentre) {
  // Mean distance from the centre of a unit square: (sqrt(2) + asinh(1)) / 6 = 0.38260...
  const double unit = (std::sqrt(2.0) + std::asinh(1.0)) / 6.0;
  for (double side : {1.0, 0.024, 0.003}) {
    const auto pts = square(side);
    EXPECT_NEAR(uniform_patch_twist_arm_m(pts, Eigen::Vector2d::Zero()), unit * side,
                kExact * side);
  }
}

TEST(UniformPatchTwistArm, PointOrderAndInteriorPointsDoNotMatter) {
  std::vector<Eigen::Vector2d> pts = {{0.5, 0.5}, {-0.5, -0.5}, {0.0, 0.1}, {0.5, -0.5},
                                      {-0.5, 0.5}, {0.5, 0.5}};
  const double unit = (std::sqrt(2.0) + std::asinh(1.0)) / 6.0;
  EXPECT_NEAR(uniform_patch_twist_arm_m(pts, Eigen::Vector2d::Zero()), unit, kExact);
}

TEST(UniformPatchTwistArm, RegularPolygonApproachesTheDisc) {
  // A disc of radius R: mean distance 2 R / 3. A 720-gon is within 1e-5 of it.
  std::vector<Eigen::Vector2d> pts;
  const int n = 720;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    pts.emplace_back(std::cos(t), std::sin(t));
  }
  EXPECT_NEAR(uniform_patch_twist_arm_m(pts, Eigen::Vector2d::Zero()), 2.0 / 3.0, 1e-5);
}

TEST(UniformPatchTwistArm, OffCentreRectangle) {
  // A 2 x 1 rectangle about one of its corners: the mean distance, by a fine midpoint sum.
  const std::vector<Eigen::Vector2d> pts = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  const int n = 2000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n / 2; ++j) {
      sum += std::hypot((i + 0.5) * 2.0 / n, (j + 0.5) * 1.0 / (n / 2));
    }
  }
  const double expected = sum / (n * (n / 2));
  EXPECT_NEAR(uniform_patch_twist_arm_m(pts, Eigen::Vector2d::Zero()), expected, 1e-6);
}

TEST(UniformPatchTwistArm, PointsAndStrips) {
  const std::vector<Eigen::Vector2d> one = {{0.3, 0.1}};
  EXPECT_EQ(uniform_patch_twist_arm_m(one, {0.3, 0.1}), 0.0);
  // A uniformly pressed segment of length L: mean distance L / 4 from its middle.
  const std::vector<Eigen::Vector2d> line = {{-0.01, 0.0}, {0.0, 0.0}, {0.01, 0.0}};
  EXPECT_NEAR(uniform_patch_twist_arm_m(line, Eigen::Vector2d::Zero()), 0.005, kExact);
}

TEST(HertzContact, RadiusFollowsTheCubeRootOfTheLoad) {
  // Hertz (Johnson, Contact Mechanics, 1985): a = (3 N R / (4 E*))^(1/3).
  const double E_eff = 4.0 / 3.0 * 1e6;
  const double a = hertz_contact_radius_m(1.5, 0.03, E_eff);
  EXPECT_NEAR(a, std::cbrt(3.0 * 1.5 * 0.03 / (4.0 * E_eff)), kExact);
  EXPECT_NEAR(a, 2.94e-3, 0.01e-3);  // the README's 30 mm fruit at 1.5 N on 1 MPa silicone
  EXPECT_NEAR(hertz_contact_radius_m(8.0 * 1.5, 0.03, E_eff), 2.0 * a, kExact);
  EXPECT_NEAR(hertz_twist_arm_m(1.5, 0.03, E_eff), 3.0 * std::numbers::pi / 16.0 * a, kExact);
}

TEST(HertzContact, NoLoadNoPatch) {
  EXPECT_EQ(hertz_contact_radius_m(0.0, 0.03, 1e6), 0.0);
  EXPECT_EQ(hertz_contact_radius_m(-1.0, 0.03, 1e6), 0.0);
  EXPECT_EQ(hertz_contact_radius_m(1.0, 0.03, 0.0), 0.0);  // a rigid pad
}

}  // namespace
}  // namespace griplab::engine
