#include "engine/convex_decomposition.h"

#include "engine/mass_properties.h"
#include "engine/mesh_import.h"
#include "tests/engine/test_shapes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace griplab::engine {
namespace {

namespace fs = std::filesystem;

// btConvexHullComputer rounds coordinates to a grid of 1/10216 of the bounding box (see the
// header): a hull vertex may be one grid step per axis off its input point.
const double kHullRounding = std::sqrt(3.0) / 10216.0;
// Solid cell centres lie half a cell inside the surface; this margin only absorbs rounding.
constexpr double kContainsMargin_m = 1e-9;

std::vector<TriangleMesh> hull_meshes(const std::vector<ConvexPart>& parts) {
  std::vector<TriangleMesh> hulls;
  for (const ConvexPart& part : parts) hulls.push_back(convex_hull_mesh(part.points_m));
  return hulls;
}

bool inside_any(const std::vector<TriangleMesh>& hulls, const Eigen::Vector3d& p_m,
                double margin_m) {
  for (const TriangleMesh& hull : hulls) {
    if (convex_hull_contains(hull, p_m, margin_m)) return true;
  }
  return false;
}

// --- convex_hull_points -----------------------------------------------------------------

TEST(ConvexHullPointsTest, CubeHullIsItsEightCorners) {
  // A finely tessellated cube: all its face and edge points are coplanar and must go.
  const double cell_m = 0.01;
  const TriangleMesh cube =
      test::make_voxel_solid(4, 4, 4, cell_m, [](int, int, int) { return true; });
  ASSERT_GT(cube.vertices_m.size(), 8u);
  const std::vector<Eigen::Vector3d> points = convex_hull_points(cube, 64);
  ASSERT_EQ(points.size(), 8u);
  for (const Eigen::Vector3d& p : points) {
    for (int k = 0; k < 3; ++k) {
      const double to_face_m = std::min(std::abs(p[k]), std::abs(p[k] - 4 * cell_m));
      EXPECT_LE(to_face_m, kHullRounding * 4 * cell_m) << p.transpose();
    }
  }
}

TEST(ConvexHullPointsTest, SimplifiesToAtMostMaxVerticesOfTheInput) {
  const double radius_m = 0.03;
  const TriangleMesh sphere = test::make_icosphere(radius_m, 3);  // 642 vertices
  for (int max_vertices : {4, 12, 40}) {
    const std::vector<Eigen::Vector3d> points = convex_hull_points(sphere, max_vertices);
    EXPECT_LE(points.size(), static_cast<std::size_t>(max_vertices));
    EXPECT_GE(points.size(), 4u);
    for (const Eigen::Vector3d& p : points) {  // input points, up to Bullet's rounding
      EXPECT_NEAR(p.norm(), radius_m, kHullRounding * 2.0 * radius_m);
    }
  }
  // Farthest-point growth spreads the points: 40 of them keep most of the ball's volume.
  const double hull_volume_m3 = signed_volume_m3(convex_hull_mesh(convex_hull_points(sphere, 40)));
  EXPECT_GT(hull_volume_m3, 0.8 * 4.0 / 3.0 * std::numbers::pi * std::pow(radius_m, 3));
}

TEST(ConvexHullPointsTest, RejectsBadArguments) {
  const TriangleMesh box = test::make_box({0.1, 0.1, 0.1});
  EXPECT_THROW((void)convex_hull_points(box, 3), std::invalid_argument);
  TriangleMesh flat = box;
  for (Eigen::Vector3d& v : flat.vertices_m) v.z() = 0.0;
  EXPECT_THROW((void)convex_hull_points(flat, 16), std::invalid_argument);
}

TEST(ConvexHullMeshTest, IsClosedOutwardAndContainsItsInterior) {
  const Eigen::Vector3d size_m(0.02, 0.04, 0.06);
  const TriangleMesh hull = convex_hull_mesh(test::make_box(size_m).vertices_m);
  EXPECT_TRUE(is_closed(hull));
  EXPECT_NEAR(signed_volume_m3(hull), size_m.prod(), 1e-12 * size_m.prod());
  EXPECT_TRUE(convex_hull_contains(hull, Eigen::Vector3d(0.009, -0.019, 0.029)));
  EXPECT_FALSE(convex_hull_contains(hull, Eigen::Vector3d(0.011, 0.0, 0.0)));
  EXPECT_TRUE(convex_hull_contains(hull, Eigen::Vector3d(0.011, 0.0, 0.0), 0.002));
}

// --- decompose_convex -------------------------------------------------------------------

// A solid of cubic cells, with its parts, checked cell by cell: every solid cell's centre is
// inside some part, and every empty cell's centre farther than the concavity bound from the
// solid is outside all parts.
void expect_parts_follow_cells(int nx, int ny, int nz, double cell_m,
                               const std::function<bool(int, int, int)>& filled) {
  const TriangleMesh solid = test::make_voxel_solid(nx, ny, nz, cell_m, filled);
  ASSERT_TRUE(is_closed(solid));
  const DecompositionSettings settings;
  const std::vector<ConvexPart> parts = decompose_convex(solid, settings);
  EXPECT_GT(parts.size(), 1u);
  EXPECT_LE(parts.size(), static_cast<std::size_t>(settings.max_parts));
  const std::vector<TriangleMesh> hulls = hull_meshes(parts);

  auto distance_to_solid_m = [&](int i, int j, int k) {
    double best = INFINITY;
    for (int a = 0; a < nx; ++a) {
      for (int b = 0; b < ny; ++b) {
        for (int c = 0; c < nz; ++c) {
          if (!filled(a, b, c)) continue;
          // Centre of cell (i, j, k) to the cube of cell (a, b, c).
          const Eigen::Vector3d gap =
              (Eigen::Vector3d(std::abs(i - a), std::abs(j - b), std::abs(k - c)) -
               Eigen::Vector3d::Constant(0.5))
                  .cwiseMax(0.0);
          best = std::min(best, cell_m * gap.norm());
        }
      }
    }
    return best;
  };
  int solid_cells = 0;
  int free_cells = 0;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      for (int k = 0; k < nz; ++k) {
        const Eigen::Vector3d centre_m = cell_m * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
        if (filled(i, j, k)) {
          ++solid_cells;
          EXPECT_TRUE(inside_any(hulls, centre_m, kContainsMargin_m))
              << "solid cell " << i << " " << j << " " << k << " is not covered";
        } else if (distance_to_solid_m(i, j, k) > settings.max_concavity_m) {
          ++free_cells;
          EXPECT_FALSE(inside_any(hulls, centre_m, 0.0))
              << "empty cell " << i << " " << j << " " << k << " is inside a part";
        }
      }
    }
  }
  EXPECT_GT(solid_cells, 0);
  EXPECT_GT(free_cells, 0);  // the notch is really tested
}

TEST(DecomposeConvexTest, LShapeIsCoveredAndItsNotchIsFree) {
  // 40 x 15 x 40 mm L in the x-z plane: a 15 mm thick foot and post, the notch above the foot.
  expect_parts_follow_cells(8, 3, 8, 0.005, [](int i, int, int k) { return i < 3 || k < 3; });
}

TEST(DecomposeConvexTest, UShapeIsCoveredAndItsSlotIsFree) {
  // 45 x 15 x 40 mm U: a 10 mm base and two 10 mm walls around a 25 mm wide slot.
  expect_parts_follow_cells(9, 3, 8, 0.005,
                            [](int i, int, int k) { return k < 2 || i < 2 || i >= 7; });
}

TEST(DecomposeConvexTest, RespectsMaxPartsAndMaxHullVertices) {
  DecompositionSettings settings;
  settings.max_parts = 2;
  settings.max_hull_vertices = 8;
  const TriangleMesh u_shape = test::make_voxel_solid(
      9, 3, 8, 0.005, [](int i, int, int k) { return k < 2 || i < 2 || i >= 7; });
  const std::vector<ConvexPart> parts = decompose_convex(u_shape, settings);
  EXPECT_EQ(parts.size(), 2u);
  for (const ConvexPart& part : parts) EXPECT_LE(part.points_m.size(), 8u);
}

TEST(DecomposeConvexTest, IsDeterministic) {
  const TriangleMesh l_shape = test::make_voxel_solid(
      8, 3, 8, 0.005, [](int i, int, int k) { return i < 3 || k < 3; });
  const std::vector<ConvexPart> first = decompose_convex(l_shape, {});
  const std::vector<ConvexPart> second = decompose_convex(l_shape, {});
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i].points_m, second[i].points_m);
}

TEST(DecomposeConvexTest, RejectsBadSettings) {
  DecompositionSettings settings;
  settings.max_parts = 0;
  settings.max_concavity_m = -1.0;
  try {
    settings.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("max_parts = 0"), std::string::npos) << message;
    EXPECT_NE(message.find("max_concavity_m = -1"), std::string::npos) << message;
  }
  EXPECT_THROW((void)decompose_convex(TriangleMesh{}, {}), std::invalid_argument);
}

// --- cups: parts follow the wall, the cavity stays free ---------------------------------

// Checks that the axis of an open cup, from `clearance_m` above its inner bottom up to its
// top, is outside every part, and that the whole surface is within `surface_tolerance_m` of
// some part.
void expect_free_cavity(const TriangleMesh& cup, const std::vector<ConvexPart>& parts,
                        double clearance_m, double surface_tolerance_m) {
  const std::vector<TriangleMesh> hulls = hull_meshes(parts);
  // The axis passes through the centre of the rim (the vertices near the top).
  const double top_m = cup.max_corner_m().z();
  Eigen::Vector3d rim_centre_m = Eigen::Vector3d::Zero();
  int rim_vertices = 0;
  for (const Eigen::Vector3d& v : cup.vertices_m) {
    if (v.z() > top_m - 0.002) {
      rim_centre_m += v;
      ++rim_vertices;
    }
  }
  ASSERT_GT(rim_vertices, 0);
  rim_centre_m /= rim_vertices;
  // Walk down the axis until the solid: that is the inner bottom.
  double inner_bottom_m = top_m;
  while (inner_bottom_m > 0.0 &&
         !test::inside_closed_mesh(cup, {rim_centre_m.x(), rim_centre_m.y(), inner_bottom_m})) {
    inner_bottom_m -= 0.0002;
  }
  ASSERT_GT(inner_bottom_m, cup.min_corner_m().z()) << "the axis does not hit a bottom";
  ASSERT_LT(inner_bottom_m, top_m - 4.0 * clearance_m) << "no cavity along the axis";

  // Up to the top: a part spanning the opening (a lid over the rim) is as wrong as one
  // filling the cavity.
  int axis_points = 0;
  for (double z = inner_bottom_m + clearance_m; z < top_m; z += 0.002) {
    ++axis_points;
    EXPECT_FALSE(inside_any(hulls, {rim_centre_m.x(), rim_centre_m.y(), z}, 0.0))
        << "the cavity point " << z - inner_bottom_m << " m above the inner bottom is in a part";
  }
  EXPECT_GT(axis_points, 10);
  int uncovered = 0;
  for (const Eigen::Vector3d& v : cup.vertices_m) {
    if (!inside_any(hulls, v, surface_tolerance_m)) ++uncovered;
  }
  EXPECT_EQ(uncovered, 0) << "of " << cup.vertices_m.size() << " surface vertices";
}

// The cavity is checked from this high above the inner bottom: the bottom's parts may reach
// up to the concavity bound (3 mm) into the cavity where the bottom curves into the wall.
constexpr double kCavityClearance_m = 0.005;
// Every surface vertex must lie within this of a part: about what a pad would feel.
constexpr double kSurfaceTolerance_m = 0.001;

TEST(DecomposeConvexTest, PaperCupPartsFollowTheWall) {
  const TriangleMesh cup = load_mesh(fs::path(GRIPLAB_SOURCE_DIR) / "assets/meshes/paper_cup.obj");
  const std::vector<ConvexPart> parts = decompose_convex(cup, DecompositionSettings{});
  expect_free_cavity(cup, parts, kCavityClearance_m, kSurfaceTolerance_m);
}

TEST(DecomposeConvexTest, YcbCupPartsFollowTheWall) {
  const fs::path file = "/work/shared/meshes/ycb/065-j_cups.obj";
  if (!fs::exists("/work/shared")) GTEST_SKIP() << "/work/shared (the YCB meshes) is absent";
  const TriangleMesh cup = load_mesh(file);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<ConvexPart> parts = decompose_convex(cup, DecompositionSettings{});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("decomposition_s", std::to_string(seconds));
  RecordProperty("parts", static_cast<int>(parts.size()));
  expect_free_cavity(cup, parts, kCavityClearance_m, kSurfaceTolerance_m);
}

}  // namespace
}  // namespace griplab::engine
