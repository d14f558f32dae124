#include "engine/mass_properties.h"

#include "engine/input_error.h"
#include "tests/engine/test_shapes.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace griplab::engine {
namespace {

// The integrals are exact: only rounding separates them from the closed forms.
constexpr double kRoundingTolerance = 1e-12;  // relative

void expect_matrix_near(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected,
                        double tolerance) {
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), tolerance) << "actual\n"
                                                                  << actual << "\nexpected\n"
                                                                  << expected;
}

// Inertia of a solid box about its centre, in its own axes.
Eigen::Matrix3d box_inertia(double mass_kg, const Eigen::Vector3d& size_m) {
  const Eigen::Vector3d sq = size_m.cwiseProduct(size_m);
  return (mass_kg / 12.0 * Eigen::Vector3d(sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y()))
      .asDiagonal();
}

TEST(MassPropertiesTest, UnitCube) {
  const MassProperties p = compute_mass_properties(test::make_box({1.0, 1.0, 1.0}), 1.0);
  EXPECT_NEAR(p.volume_m3, 1.0, kRoundingTolerance);
  EXPECT_NEAR(p.mass_kg, 1.0, 0.0);
  EXPECT_LT(p.com_m.norm(), kRoundingTolerance);
  expect_matrix_near(p.inertia_com_kgm2, Eigen::Matrix3d::Identity() / 6.0, kRoundingTolerance);
  EXPECT_LT((p.principal_moments_kgm2 - Eigen::Vector3d::Constant(1.0 / 6.0)).norm(),
            kRoundingTolerance);
}

TEST(MassPropertiesTest, BoxOfDistinctSides) {
  const Eigen::Vector3d size_m(0.02, 0.05, 0.11);
  const double mass_kg = 0.3;
  const Eigen::Vector3d centre_m(0.4, -0.2, 0.7);  // far from the origin relative to its size
  const MassProperties p = compute_mass_properties(test::make_box(size_m, centre_m), mass_kg);
  const Eigen::Matrix3d expected = box_inertia(mass_kg, size_m);
  const double inertia_scale = expected.maxCoeff();

  EXPECT_NEAR(p.volume_m3, size_m.prod(), kRoundingTolerance * size_m.prod());
  EXPECT_LT((p.com_m - centre_m).norm(), kRoundingTolerance);
  expect_matrix_near(p.inertia_com_kgm2, expected, kRoundingTolerance * inertia_scale);
  // Ascending moments: I_z = m (a^2 + b^2) / 12 involves the two short sides, so it is the
  // smallest, and I_x the largest.
  EXPECT_NEAR(p.principal_moments_kgm2[0], expected(2, 2), kRoundingTolerance * inertia_scale);
  EXPECT_NEAR(p.principal_moments_kgm2[1], expected(1, 1), kRoundingTolerance * inertia_scale);
  EXPECT_NEAR(p.principal_moments_kgm2[2], expected(0, 0), kRoundingTolerance * inertia_scale);
  EXPECT_NEAR(std::abs(p.principal_axes_M.col(0).z()), 1.0, kRoundingTolerance);
  EXPECT_NEAR(std::abs(p.principal_axes_M.col(2).x()), 1.0, kRoundingTolerance);
}

TEST(MassPropertiesTest, RotatedAndTranslatedBox) {
  const Eigen::Vector3d size_m(0.03, 0.06, 0.1);
  const double mass_kg = 0.5;
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized())).toRotationMatrix();
  const Eigen::Vector3d t_m(0.05, -0.03, 0.2);
  TriangleMesh mesh = test::make_box(size_m);
  for (Eigen::Vector3d& v : mesh.vertices_m) v = R * v + t_m;

  const MassProperties p = compute_mass_properties(mesh, mass_kg);
  const Eigen::Matrix3d box = box_inertia(mass_kg, size_m);
  const double inertia_scale = box.maxCoeff();
  EXPECT_LT((p.com_m - t_m).norm(), kRoundingTolerance);
  expect_matrix_near(p.inertia_com_kgm2, R * box * R.transpose(),
                     kRoundingTolerance * inertia_scale);
  // The principal axes are the box's axes (up to sign), in ascending order of moment: z, y, x.
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::abs(p.principal_axes_M.col(k).dot(R.col(2 - k))), 1.0, 1e-9) << k;
  }
  EXPECT_NEAR(p.principal_axes_M.determinant(), 1.0, kRoundingTolerance);
  const Eigen::Matrix3d reassembled =
      p.principal_axes_M * p.principal_moments_kgm2.asDiagonal() * p.principal_axes_M.transpose();
  expect_matrix_near(reassembled, p.inertia_com_kgm2, kRoundingTolerance * inertia_scale);
}

TEST(MassPropertiesTest, TessellatedSphereWithinItsDiscretizationError) {
  const double radius_m = 0.04;
  const double mass_kg = 0.2;
  const TriangleMesh sphere = test::make_icosphere(radius_m, 4);  // 5120 triangles
  // The polyhedron lies between the ball of its smallest face distance and the ball of its
  // vertices, so its volume, and its trace of inertia per unit mass, lie between the two
  // balls'. It keeps the icosahedron's symmetry, so its inertia is isotropic: each principal
  // moment is a third of the trace and obeys the same bounds.
  double inner_radius_m = radius_m;
  for (const auto& t : sphere.triangles) {
    const Eigen::Vector3d& a = sphere.vertices_m[t[0]];
    const Eigen::Vector3d n =
        (sphere.vertices_m[t[1]] - a).cross(sphere.vertices_m[t[2]] - a).normalized();
    inner_radius_m = std::min(inner_radius_m, n.dot(a));
  }
  const double discretization_error = 1.0 - std::pow(inner_radius_m / radius_m, 3);
  ASSERT_LT(discretization_error, 0.01);  // the test is only meaningful for a fine mesh

  const MassProperties p = compute_mass_properties(sphere, mass_kg);
  const double ball_volume_m3 = 4.0 / 3.0 * std::numbers::pi * std::pow(radius_m, 3);
  const double ball_moment_kgm2 = 0.4 * mass_kg * radius_m * radius_m;
  EXPECT_LE(p.volume_m3, ball_volume_m3);
  EXPECT_GE(p.volume_m3, ball_volume_m3 * (1.0 - discretization_error));
  EXPECT_LT(p.com_m.norm(), kRoundingTolerance);
  expect_matrix_near(p.inertia_com_kgm2,
                     p.inertia_com_kgm2.trace() / 3.0 * Eigen::Matrix3d::Identity(),
                     kRoundingTolerance * ball_moment_kgm2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(p.principal_moments_kgm2[k], ball_moment_kgm2) << k;
    EXPECT_GE(p.principal_moments_kgm2[k], ball_moment_kgm2 * (1.0 - discretization_error)) << k;
  }
}

TEST(MassPropertiesTest, CentreOfMassOfAnLShape) {
  // An L in the x-z plane, 1 cm cells: a 4 x 1 x 1 foot plus a 1 x 1 x 3 post on its left end.
  const double cell_m = 0.01;
  const TriangleMesh l_shape =
      test::make_voxel_solid(4, 1, 4, cell_m, [](int i, int, int k) { return k == 0 || i == 0; });
  const double mass_kg = 1.4;
  const MassProperties p = compute_mass_properties(l_shape, mass_kg);

  // Composite of two boxes: foot [0,4]x[0,1]x[0,1] (4 cells), post [0,1]x[0,1]x[1,4] (3 cells).
  const double cell_mass_kg = mass_kg / 7.0;
  const Eigen::Vector3d foot_c(2.0, 0.5, 0.5), post_c(0.5, 0.5, 2.5);  // in cells
  const Eigen::Vector3d com_cells = (4.0 * foot_c + 3.0 * post_c) / 7.0;
  const double volume_m3 = 7.0 * std::pow(cell_m, 3);
  EXPECT_NEAR(p.volume_m3, volume_m3, kRoundingTolerance * volume_m3);
  EXPECT_LT((p.com_m - cell_m * com_cells).norm(), kRoundingTolerance);

  auto shifted = [&](double m, const Eigen::Vector3d& size_cells, const Eigen::Vector3d& c) {
    const Eigen::Vector3d d = cell_m * (c - com_cells);  // parallel-axis theorem
    return Eigen::Matrix3d(box_inertia(m, cell_m * size_cells) +
                           m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d expected = shifted(4.0 * cell_mass_kg, {4.0, 1.0, 1.0}, foot_c) +
                                   shifted(3.0 * cell_mass_kg, {1.0, 1.0, 3.0}, post_c);
  expect_matrix_near(p.inertia_com_kgm2, expected, kRoundingTolerance * expected.maxCoeff());
  EXPECT_GT(std::abs(p.inertia_com_kgm2(0, 2)), 0.1 * expected.maxCoeff());  // a real product
}

TEST(MassPropertiesTest, SignedVolumeIsNegativeInsideOut) {
  TriangleMesh box = test::make_box({0.1, 0.2, 0.3});
  EXPECT_NEAR(signed_volume_m3(box), 0.006, kRoundingTolerance);
  for (auto& t : box.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(signed_volume_m3(box), -0.006, kRoundingTolerance);
  EXPECT_THROW((void)compute_mass_properties(box, 1.0), InputError);
}

TEST(MassPropertiesTest, RejectsBadMassAndOpenMeshes) {
  const TriangleMesh box = test::make_box({0.1, 0.1, 0.1});
  EXPECT_THROW((void)compute_mass_properties(box, 0.0), std::invalid_argument);
  EXPECT_THROW((void)compute_mass_properties(box, -1.0), std::invalid_argument);
  EXPECT_THROW((void)compute_mass_properties(box, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  TriangleMesh open = box;
  open.triangles.pop_back();
  EXPECT_THROW((void)compute_mass_properties(open, 1.0), InputError);
  EXPECT_THROW((void)compute_mass_properties(TriangleMesh{}, 1.0), InputError);
}

}  // namespace
}  // namespace griplab::engine
