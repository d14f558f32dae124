// The object estimate from one view (engine/grasp/visible_object.h) against closed forms: the
// half of a sphere and of a box that a camera sees is completed to the whole footprint and
// height; too few or non-finite points give no estimate, with the reason.

#include "engine/grasp/visible_object.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace griplab::engine {
namespace {

const Eigen::Vector3d kEye(0.8 * std::cos(0.87), 0.0, 0.8 * std::sin(0.87));

/// Points on a sphere resting on the table that the eye sees (outward normal towards it).
std::vector<Eigen::Vector3d> visible_sphere(double r) {
  const Eigen::Vector3d c(0.0, 0.0, r);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 4000; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / 4000.0, rho = std::sqrt(1.0 - z * z), a = 2.39996323 * i;
    const Eigen::Vector3d n(rho * std::cos(a), rho * std::sin(a), z);
    if (n.dot(kEye - (c + r * n)) > 0.0) out.push_back(c + r * n);
  }
  return out;
}

/// The top face and the two faces towards the eye of a box on the table, yawed by `yaw`.
std::vector<Eigen::Vector3d> visible_box(const Eigen::Vector3d& size, double yaw) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d c(0.0, 0.0, 0.5 * size.z());
  std::vector<Eigen::Vector3d> out;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      const Eigen::Vector3d n = R.col(axis) * side;
      if (axis == 2 && side < 0.0) continue;
      if (n.dot(kEye - c) <= 0.5 * size[axis]) continue;  // faces away
      for (int i = 0; i <= 20; ++i) {
        for (int j = 0; j <= 20; ++j) {
          Eigen::Vector3d q = Eigen::Vector3d::Zero();
          q[axis] = 0.5 * side * size[axis];
          q[(axis + 1) % 3] = (i / 20.0 - 0.5) * size[(axis + 1) % 3];
          q[(axis + 2) % 3] = (j / 20.0 - 0.5) * size[(axis + 2) % 3];
          out.push_back(c + R * q);
        }
      }
    }
  }
  return out;
}

TEST(VisibleObject, ASphereSeenFromAboveIsCompletedToItsWholeWidthAndHeight) {
  const double r = 0.04;
  const VisibleObjectEstimate e = estimate_visible_object(visible_sphere(r), 0.0, kEye);
  ASSERT_TRUE(e.object) << e.problem;
  for (int k = 0; k < 8; ++k) {
    const double a = std::numbers::pi * k / 8;
    EXPECT_NEAR(width_along(e.object->shape_W, Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)), 2.0 * r, 0.002) << a;
  }
  EXPECT_NEAR(e.object->top_z_m, 2.0 * r, 1e-4);
  EXPECT_NEAR(e.object->com_estimate_W.x(), 0.0, 0.001);
  EXPECT_NEAR(e.object->com_estimate_W.y(), 0.0, 0.001);
  EXPECT_NEAR(e.object->com_estimate_W.z(), r, 1e-4);
}

TEST(VisibleObject, ABoxIsCompletedToItsFootprintAndItsAxesFound) {
  const Eigen::Vector3d size(0.09, 0.05, 0.06);
  const VisibleObjectEstimate e = estimate_visible_object(visible_box(size, 0.4), 0.0, kEye);
  ASSERT_TRUE(e.object) << e.problem;
  const Eigen::Vector3d long_W(std::cos(0.4), std::sin(0.4), 0.0), short_W(-std::sin(0.4), std::cos(0.4), 0.0);
  EXPECT_NEAR(width_along(e.object->shape_W, long_W), size.x(), 0.002);
  EXPECT_NEAR(width_along(e.object->shape_W, short_W), size.y(), 0.002);
  EXPECT_NEAR(std::abs(e.object->T_W_F.linear().col(0).dot(long_W)), 1.0, 1e-6) << "x_F along the long side";
  EXPECT_NEAR(e.object->top_z_m, size.z(), 1e-9);
}

TEST(VisibleObject, TooFewOrNonFinitePointsGiveNoEstimate) {
  EXPECT_FALSE(estimate_visible_object({}, 0.0, kEye).object);
  EXPECT_NE(estimate_visible_object({}, 0.0, kEye).problem.find("saw 0 points"), std::string::npos);
  std::vector<Eigen::Vector3d> points = visible_sphere(0.03);
  const std::size_t finite = points.size();
  points.insert(points.end(), 100, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  points.emplace_back(0.0, 0.0, -0.5);  // below the table
  const VisibleObjectEstimate e = estimate_visible_object(points, 0.0, kEye);
  ASSERT_TRUE(e.object);
  EXPECT_EQ(e.object->points_used, finite);
  const std::vector<Eigen::Vector3d> nan_only(500, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(estimate_visible_object(nan_only, 0.0, kEye).object);
}

}  // namespace
}  // namespace griplab::engine
