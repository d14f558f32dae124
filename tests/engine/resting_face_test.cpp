#include "engine/resting_face.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace griplab::engine {
namespace {

// convex_hull_mesh rounds vertices to 1/10216 of the bounding box (about 4 um for 40 mm).
constexpr double kRounding_m = 1e-5;
constexpr double kHalf_m = 0.02;  // a 40 mm cube

/// The corners of the 40 mm cube centred at the origin, plus a 5 x 5 grid on its bottom face
/// (a scan's triangulated flat base: many coplanar vertices, one face).
std::vector<Eigen::Vector3d> cube_points() {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 8; ++i) {
    p.emplace_back((i & 1) ? kHalf_m : -kHalf_m, (i & 2) ? kHalf_m : -kHalf_m,
                   (i & 4) ? kHalf_m : -kHalf_m);
  }
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) p.emplace_back(-kHalf_m + 0.01 * i, -kHalf_m + 0.01 * j, -kHalf_m);
  }
  return p;
}

TEST(RestingFace, CubeRestsOnTheFaceBelowItsCentreWithHalfItsSideAsMargin) {
  const RestingFace face =
      resting_face(cube_points(), Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(face.normal.z(), -1.0, 1e-9);
  EXPECT_NEAR(face.stability_margin_m, kHalf_m, kRounding_m);
  // The support polygon is the square, not the 25 grid points nor a single triangle.
  ASSERT_EQ(face.support_points_m.size(), 4u);
  for (const Eigen::Vector3d& p : face.support_points_m) {
    EXPECT_NEAR(p.z(), -kHalf_m, kRounding_m);
    EXPECT_NEAR(std::abs(p.x()), kHalf_m, kRounding_m);
    EXPECT_NEAR(std::abs(p.y()), kHalf_m, kRounding_m);
  }
}

TEST(RestingFace, OffCentreMassMeasuresItsDistanceToTheNearestEdge) {
  // 5 mm towards +x and 12 mm towards -y: the nearest bottom edge is y = -20 mm, 8 mm away.
  const RestingFace face = resting_face(cube_points(), Eigen::Vector3d(0.005, -0.012, 0.01),
                                        -Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(face.normal.z(), -1.0, 1e-9);
  EXPECT_NEAR(face.stability_margin_m, 0.008, kRounding_m);
}

TEST(RestingFace, MarginallyStableFaceGivesWayToTheNearestStableOne) {
  // The centre of mass 0.1 mm inside the bottom face's +x edge: stable in exact arithmetic,
  // but below the 0.2 mm margin. Of the stable faces, +x is nearest to a down tilted towards
  // +x (the -y and +y faces see the centre of mass 0.1 mm inside their edges too).
  const Eigen::Vector3d com(kHalf_m - 0.0001, 0.0, 0.0);
  const Eigen::Vector3d down = Eigen::Vector3d(0.1, 0.0, -1.0).normalized();
  const RestingFace face = resting_face(cube_points(), com, down);
  EXPECT_NEAR(face.normal.x(), 1.0, 1e-9);
  EXPECT_NEAR(face.stability_margin_m, kHalf_m, kRounding_m);
  // With the margin requirement lowered to 0.05 mm the bottom face is kept.
  RestingFaceSettings lenient;
  lenient.min_stability_margin_m = 5e-5;
  const RestingFace kept = resting_face(cube_points(), com, down, lenient);
  EXPECT_NEAR(kept.normal.z(), -1.0, 1e-9);
  EXPECT_NEAR(kept.stability_margin_m, 0.0001, kRounding_m);
}

TEST(RestingFace, WedgeRestsOnTheStableFaceNearestTheDownDirection) {
  // A right triangular prism: legs 40 mm along x and z, 20 mm deep along y; centroid
  // (13.3, 10, 13.3) mm. Every face is stable; which one it rests on follows `down`.
  const std::vector<Eigen::Vector3d> p = {
      {0, 0, 0}, {0.04, 0, 0}, {0, 0, 0.04}, {0, 0.02, 0}, {0.04, 0.02, 0}, {0, 0.02, 0.04}};
  const Eigen::Vector3d com(0.04 / 3.0, 0.01, 0.04 / 3.0);
  // On its 45-degree slope (56.6 x 20 mm): the centroid projects onto its centre (20, 10,
  // 20) mm, 28.3 mm from the slope's ends and 10 mm from its long edges.
  const Eigen::Vector3d slope_out = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  const RestingFace slope = resting_face(p, com, slope_out);
  EXPECT_NEAR(slope.normal.dot(slope_out), 1.0, 1e-9);
  EXPECT_NEAR(slope.stability_margin_m, 0.01, kRounding_m);
  EXPECT_EQ(slope.support_points_m.size(), 4u);
  // Standing on its 40 x 20 mm back face (x = 0): (y, z) = (10, 13.3) mm, 10 mm from y = 0.
  const RestingFace back = resting_face(p, com, -Eigen::Vector3d::UnitX());
  EXPECT_NEAR(back.normal.x(), -1.0, 1e-9);
  EXPECT_NEAR(back.stability_margin_m, 0.01, kRounding_m);
  // On a triangular end (y = 0): (x, z) = (13.3, 13.3) mm, 13.3 mm from both legs and 9.4 mm
  // from the hypotenuse.
  const RestingFace end = resting_face(p, com, -Eigen::Vector3d::UnitY());
  EXPECT_NEAR(end.normal.y(), -1.0, 1e-9);
  EXPECT_NEAR(end.stability_margin_m, (0.04 - 2.0 * 0.04 / 3.0) / std::sqrt(2.0), kRounding_m);
  EXPECT_EQ(end.support_points_m.size(), 3u);
}

TEST(RestingFace, FlatPointSetIsRejected) {
  const std::vector<Eigen::Vector3d> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_THROW((void)resting_face(flat, Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ()),
               std::invalid_argument);
}

}  // namespace
}  // namespace griplab::engine
