// The centre of mass of an object (engine/object_spec.h, bullet_object_shape.h): the centroid
// plus com_offset_m plus com_offset_fraction times the shape's half-extent, with the inertia
// moved to it by the parallel-axis theorem, for primitives and for a mesh; and the fraction's
// refused values.

#include "engine/bullet_object_shape.h"
#include "engine/prepared_mesh.h"

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include <filesystem>

namespace griplab::engine {
namespace {

constexpr double kTight = 1e-12;

ObjectSpec box_spec() {
  ObjectSpec o;
  o.shape = ShapeKind::box;
  o.size_m = Eigen::Vector3d(0.10, 0.04, 0.02);
  o.mass_kg = 0.2;
  return o;
}

TEST(ObjectComOffset, FractionsScaleWithTheHalfExtentAndAddToTheOffsetInMetres) {
  ObjectSpec o = box_spec();
  o.com_offset_m = Eigen::Vector3d(0.001, 0.0, 0.0);
  o.com_offset_fraction = Eigen::Vector3d(0.3, -0.5, 0.25);
  const BulletObjectShape shape = build_object_shape(o, 0.0);
  const Eigen::Vector3d expected(0.001 + 0.3 * 0.05, -0.5 * 0.02, 0.25 * 0.01);
  EXPECT_LT((shape.T_O_B.translation() - expected).norm(), kTight);

  // Parallel axes: the principal moments about the offset centre of mass are the eigenvalues of
  // I_c + m (|d|^2 1 - d d^T), I_c the box's own (m / 12 (b^2 + c^2), ...).
  const Eigen::Vector3d s = o.size_m;
  Eigen::Matrix3d I = Eigen::Vector3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                                      s.x() * s.x() + s.y() * s.y()).asDiagonal();
  I *= o.mass_kg / 12.0;
  I += o.mass_kg * (expected.squaredNorm() * Eigen::Matrix3d::Identity() - expected * expected.transpose());
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  EXPECT_LT((shape.principal_inertia_kgm2 - moments).norm(), 1e-15);

  ObjectSpec sphere;
  sphere.shape = ShapeKind::sphere;
  sphere.size_m = Eigen::Vector3d(0.03, 0.0, 0.0);
  sphere.com_offset_fraction = Eigen::Vector3d(0.0, 0.0, -0.2);
  EXPECT_LT((build_object_shape(sphere, 0.0).T_O_B.translation() - Eigen::Vector3d(0.0, 0.0, -0.006)).norm(),
            kTight);
}

TEST(ObjectComOffset, AMeshUsesItsVerticesBounds) {
  ObjectSpec o;
  o.shape = ShapeKind::mesh;
  o.mesh_file = std::filesystem::path(GRIPLAB_SOURCE_DIR) / "assets/meshes/egg.obj";
  const std::shared_ptr<const PreparedMesh> plain = prepare_mesh(o);
  // The egg card: 44 x 58 x 44 mm.
  EXPECT_NEAR(plain->half_extent_O.y(), 0.029, 5e-4);
  o.com_offset_fraction = Eigen::Vector3d(0.0, 0.3, 0.0);
  o.prepared_mesh = prepare_mesh(o);
  EXPECT_NE(prepared_mesh_key(o), prepared_mesh_key(ObjectSpec{}));
  const BulletObjectShape shape = build_object_shape(o, 0.0);
  const Eigen::Vector3d expected = plain->unit_mass.com_m + Eigen::Vector3d(0.0, 0.3 * plain->half_extent_O.y(), 0.0);
  EXPECT_LT((shape.T_O_B.translation() - expected).norm(), kTight);
}

TEST(ObjectComOffset, RefusesAFractionBeyondHalfTheHalfExtent) {
  ObjectSpec o = box_spec();
  o.com_offset_fraction = Eigen::Vector3d(0.5, -0.5, 0.0);
  EXPECT_TRUE(o.validate().empty());
  o.com_offset_fraction = Eigen::Vector3d(0.0, 0.51, 0.0);
  const std::vector<std::string> errors = o.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("com_offset_y_fraction"), std::string::npos) << errors[0];
}

}  // namespace
}  // namespace griplab::engine
