// FCL distances between object geometries (engine/distance_geometry.h) against closed forms:
// sphere-sphere |c1 - c2| - r1 - r2, box-plane (a thin slab) the height of the lowest corner,
// and a mesh cube against the same cube as a primitive.

#include "engine/distance_geometry.h"
#include "engine/prepared_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace griplab::engine {
namespace {

constexpr double kTolerance_m = 1e-9;

ObjectSpec sphere(double r) {
  ObjectSpec o;
  o.shape = ShapeKind::sphere;
  o.size_m = Eigen::Vector3d(r, r, r);
  return o;
}

ObjectSpec box(const Eigen::Vector3d& size) {
  ObjectSpec o;
  o.shape = ShapeKind::box;
  o.size_m = size;
  return o;
}

Eigen::Isometry3d at(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

TEST(DistanceGeometry, SphereSphereIsCentreDistanceLessRadii) {
  const DistanceGeometry a(sphere(0.03));
  const DistanceGeometry b(sphere(0.05));
  for (const Eigen::Vector3d& c : {Eigen::Vector3d(0.2, 0, 0), Eigen::Vector3d(0.1, -0.07, 0.03),
                                  Eigen::Vector3d(0.0, 0.0, 0.0801)}) {
    EXPECT_NEAR(distance_m(a, at(Eigen::Vector3d::Zero()), b, at(c)), c.norm() - 0.08, kTolerance_m) << c.transpose();
  }
  EXPECT_EQ(distance_m(a, at(Eigen::Vector3d::Zero()), b, at(Eigen::Vector3d(0.05, 0, 0))), 0.0) << "overlap: 0";
}

TEST(DistanceGeometry, TiltedBoxAbovePlaneIsItsLowestCorner) {
  const DistanceGeometry slab(box(Eigen::Vector3d(2.0, 2.0, 0.01)));  // top face at z = 0
  const DistanceGeometry cube(box(Eigen::Vector3d(0.04, 0.06, 0.08)));
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY())).toRotationMatrix();
  const Eigen::Vector3d centre(0.1, 0.2, 0.12);
  double lowest = INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d c_O(corner & 1 ? 0.02 : -0.02, corner & 2 ? 0.03 : -0.03, corner & 4 ? 0.04 : -0.04);
    lowest = std::min(lowest, (centre + R * c_O).z());
  }
  EXPECT_NEAR(distance_m(cube, at(centre, R), slab, at(Eigen::Vector3d(0, 0, -0.005))), lowest, 1e-7);
}

TEST(DistanceGeometry, MeshCubeMeasuresAsTheBoxItIs) {
  const auto file = std::filesystem::path(GRIPLAB_BINARY_DIR) / "distance_geometry_cube.obj";
  {
    std::ofstream obj(file);
    for (int v = 0; v < 8; ++v) {
      obj << "v " << (v & 1 ? 20 : -20) << ' ' << (v & 2 ? 20 : -20) << ' ' << (v & 4 ? 20 : -20) << "\n";
    }
    // Faces, outward counter-clockwise (1-based).
    obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  }
  ObjectSpec mesh;
  mesh.shape = ShapeKind::mesh;
  mesh.mesh_file = file;
  mesh.mesh_scale_to_m = 0.001;
  const DistanceGeometry as_mesh(mesh);
  const DistanceGeometry as_box(box(Eigen::Vector3d(0.04, 0.04, 0.04)));
  const DistanceGeometry probe(sphere(0.01));
  for (const Eigen::Vector3d& c : {Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.05, 0.05, 0.05),
                                   Eigen::Vector3d(-0.03, 0.01, 0.2)}) {
    const double d_box = distance_m(probe, at(c), as_box, at(Eigen::Vector3d::Zero()));
    EXPECT_NEAR(distance_m(probe, at(c), as_mesh, at(Eigen::Vector3d::Zero())), d_box, 1e-6) << c.transpose();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace griplab::engine
