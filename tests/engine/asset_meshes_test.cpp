// The project's object meshes (assets/meshes/*.obj, written by generate_meshes.py) load as
// closed solids in metres with the sizes their object cards rely on.

#include "engine/mass_properties.h"
#include "engine/mesh_import.h"
#include "tests/engine/test_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <ostream>
#include <string>

namespace griplab::engine {
namespace {

namespace fs = std::filesystem;

// Coordinates are written with 7 decimals of metres.
constexpr double kWrittenRounding_m = 1e-7;
// 40 segments around: an inscribed polygon loses 1 - sin(2 pi / 40) / (2 pi / 40) = 0.4 % of
// a circle's area, and the rings along the profile lose about as much again.
constexpr double kDiscretizedVolumeTolerance = 0.015;

struct AssetMesh {
  const char* name;
  Eigen::Vector3d size_m;  // nominal bounding box
};

class AssetMeshesTest : public ::testing::TestWithParam<AssetMesh> {};

TEST_P(AssetMeshesTest, IsClosedCentredOnZAndRestsOnTheTable) {
  const AssetMesh asset = GetParam();
  const TriangleMesh mesh = load_mesh(fs::path(GRIPLAB_SOURCE_DIR) / "assets/meshes" /
                                      (std::string(asset.name) + ".obj"));
  EXPECT_TRUE(is_closed(mesh));
  EXPECT_GE(mesh.triangles.size(), 300u);
  EXPECT_LE(mesh.triangles.size(), 2000u);
  const Eigen::Vector3d lo = mesh.min_corner_m();
  const Eigen::Vector3d hi = mesh.max_corner_m();
  EXPECT_EQ(lo.z(), 0.0);
  EXPECT_LE(std::abs(lo.x() + hi.x()), 2 * kWrittenRounding_m);
  EXPECT_LE(std::abs(lo.y() + hi.y()), 2 * kWrittenRounding_m);
  EXPECT_LE(((hi - lo) - asset.size_m).cwiseAbs().maxCoeff(), 2 * kWrittenRounding_m)
      << "size " << (hi - lo).transpose();
  EXPECT_GT(compute_mass_properties(mesh, 0.1).volume_m3, 0.0);
}

void PrintTo(const AssetMesh& asset, std::ostream* out) { *out << asset.name; }

INSTANTIATE_TEST_SUITE_P(
    Objects, AssetMeshesTest,
    ::testing::Values(AssetMesh{"tomato", {0.070, 0.070, 0.060}},
                      AssetMesh{"egg", {0.044, 0.058, 0.044}},  // lying on its side
                      AssetMesh{"muffin", {0.068, 0.068, 0.060}},
                      AssetMesh{"ball", {0.065, 0.065, 0.065}},
                      AssetMesh{"paper_cup", {0.075, 0.075, 0.090}}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(AssetMeshesVolumeTest, RoundObjectsMatchTheirClosedForms) {
  const fs::path dir = fs::path(GRIPLAB_SOURCE_DIR) / "assets/meshes";
  const double ball_m3 = 4.0 / 3.0 * std::numbers::pi * std::pow(0.0325, 3);
  const double tomato_m3 = 4.0 / 3.0 * std::numbers::pi * 0.035 * 0.035 * 0.030;  // oblate spheroid
  EXPECT_NEAR(signed_volume_m3(load_mesh(dir / "ball.obj")), ball_m3,
              kDiscretizedVolumeTolerance * ball_m3);
  EXPECT_NEAR(signed_volume_m3(load_mesh(dir / "tomato.obj")), tomato_m3,
              kDiscretizedVolumeTolerance * tomato_m3);
}

TEST(AssetMeshesVolumeTest, PaperCupIsAThinShellAroundAnEmptyCavity) {
  const TriangleMesh cup = load_mesh(fs::path(GRIPLAB_SOURCE_DIR) / "assets/meshes/paper_cup.obj");
  const double wall_m = 0.0015;
  for (double z = 0.01; z < 0.09; z += 0.01) {
    const double outer_r_m = 0.0275 + (0.0375 - 0.0275) * z / 0.090;
    EXPECT_FALSE(test::inside_closed_mesh(cup, {0.0, 0.0, z})) << "axis at z = " << z;
    EXPECT_TRUE(test::inside_closed_mesh(cup, {outer_r_m - 0.5 * wall_m, 0.0, z})) << z;
    EXPECT_FALSE(test::inside_closed_mesh(cup, {outer_r_m - 1.5 * wall_m, 0.0, z})) << z;
  }
  EXPECT_TRUE(test::inside_closed_mesh(cup, {0.0, 0.0, 0.5 * wall_m}));  // the bottom
}

}  // namespace
}  // namespace griplab::engine
