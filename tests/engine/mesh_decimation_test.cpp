#include "engine/mesh_decimation.h"

#include "engine/mass_properties.h"
#include "engine/mesh_import.h"
#include "tests/engine/test_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace griplab::engine {
namespace {

namespace fs = std::filesystem;

constexpr double kRoundingTolerance = 1e-12;  // relative

TEST(MeshDecimationTest, FlatFacedSolidKeepsItsShapeExactly) {
  // A tessellated L: collapses inside its flat faces move no surface.
  const TriangleMesh l_shape =
      test::make_voxel_solid(8, 3, 8, 0.005, [](int i, int, int k) { return i < 3 || k < 3; });
  const TriangleMesh coarse = decimate_mesh(l_shape, 60);
  EXPECT_LE(coarse.triangles.size(), 60u);
  EXPECT_LT(coarse.triangles.size(), l_shape.triangles.size() / 4);
  EXPECT_TRUE(is_closed(coarse));
  const double volume_m3 = signed_volume_m3(l_shape);
  EXPECT_NEAR(signed_volume_m3(coarse), volume_m3, kRoundingTolerance * volume_m3);
  for (const Eigen::Vector3d& v : coarse.vertices_m) {  // every corner stays on the surface
    EXPECT_TRUE((l_shape.min_corner_m().array() <= v.array() + 1e-12).all() &&
                (v.array() <= l_shape.max_corner_m().array() + 1e-12).all());
  }
}

TEST(MeshDecimationTest, SphereStaysClosedAndRound) {
  const double radius_m = 0.03;
  const TriangleMesh sphere = test::make_icosphere(radius_m, 4);  // 5120 triangles
  const TriangleMesh coarse = decimate_mesh(sphere, 500);
  EXPECT_LE(coarse.triangles.size(), 500u);
  EXPECT_TRUE(is_closed(coarse));
  // Quadrics keep vertices near the tangent planes: within 2 % of the radius, and the
  // volume within the error of an inscribed 500-triangle polyhedron (a few percent).
  for (const Eigen::Vector3d& v : coarse.vertices_m)
    EXPECT_NEAR(v.norm(), radius_m, 0.02 * radius_m);
  const double ball_m3 = 4.0 / 3.0 * std::numbers::pi * std::pow(radius_m, 3);
  EXPECT_NEAR(signed_volume_m3(coarse), ball_m3, 0.03 * ball_m3);
}

TEST(MeshDecimationTest, IsDeterministicAndLeavesSmallMeshesAlone) {
  const TriangleMesh sphere = test::make_icosphere(0.03, 3);
  const TriangleMesh a = decimate_mesh(sphere, 300);
  const TriangleMesh b = decimate_mesh(sphere, 300);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.vertices_m, b.vertices_m);
  const TriangleMesh same = decimate_mesh(sphere, sphere.triangles.size());
  EXPECT_EQ(same.triangles, sphere.triangles);
  EXPECT_EQ(same.vertices_m, sphere.vertices_m);
}

TEST(MeshDecimationTest, ThinWalledCupKeepsBothWalls) {
  // The 1.5 mm wall of the paper cup survives a 4x reduction: still closed, same volume (its
  // surfaces are ruled, so the collapses are exact), and the cavity is still empty.
  const TriangleMesh cup = load_mesh(fs::path(GRIPLAB_SOURCE_DIR) / "assets/meshes/paper_cup.obj");
  const TriangleMesh coarse = decimate_mesh(cup, 500);
  EXPECT_LE(coarse.triangles.size(), 500u);
  EXPECT_TRUE(is_closed(coarse));
  const double volume_m3 = signed_volume_m3(cup);
  EXPECT_NEAR(signed_volume_m3(coarse), volume_m3, 1e-3 * volume_m3);
  for (double z = 0.01; z < 0.09; z += 0.01) {
    EXPECT_FALSE(test::inside_closed_mesh(coarse, {0.0, 0.0, z})) << z;
  }
  EXPECT_TRUE(test::inside_closed_mesh(coarse, {0.0, 0.0, 0.00075}));  // in the bottom
}

TEST(MeshDecimationTest, YcbScansStayClosedWithTheirVolume) {
  const fs::path dir = "/work/shared/meshes/ycb";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " (the YCB meshes) is absent";
  for (const char* name : {"065-j_cups.obj", "025_mug.obj", "013_apple.obj"}) {
    SCOPED_TRACE(name);
    const TriangleMesh scan = load_mesh(dir / name);
    const TriangleMesh coarse = decimate_mesh(scan, 1500);
    EXPECT_LE(coarse.triangles.size(), 1500u);
    EXPECT_TRUE(is_closed(coarse));
    const double volume_m3 = signed_volume_m3(scan);
    EXPECT_NEAR(signed_volume_m3(coarse), volume_m3, 0.01 * volume_m3);
  }
}

}  // namespace
}  // namespace griplab::engine
