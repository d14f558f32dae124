#include "engine/bullet_object_shape.h"

#include "engine/prepared_mesh.h"

#include "engine/input_error.h"
#include "engine/mass_properties.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <numbers>

namespace griplab::engine {
namespace {

btVector3 to_bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

btTransform to_bt(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.rotation();
  btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                    R(2, 2));
  return btTransform(basis, to_bt(Eigen::Vector3d(T.translation())));
}

/// Inertia tensor (about the centroid, shape axes) of a solid primitive of mass m.
Eigen::Matrix3d primitive_inertia(const ObjectSpec& s) {
  const double m = s.mass_kg;
  Eigen::Vector3d d = Eigen::Vector3d::Ones();
  switch (s.shape) {
    case ShapeKind::box: {
      const Eigen::Vector3d e = s.size_m.cwiseProduct(s.size_m);
      d = m / 12.0 * Eigen::Vector3d(e.y() + e.z(), e.x() + e.z(), e.x() + e.y());
      break;
    }
    case ShapeKind::sphere: {
      const double r = s.size_m[0];
      d = Eigen::Vector3d::Constant(0.4 * m * r * r);
      break;
    }
    case ShapeKind::cylinder: {
      const double r = s.size_m[0];
      const double h = s.size_m[2];
      const double ixx = m * (3.0 * r * r + h * h) / 12.0;
      d = Eigen::Vector3d(ixx, ixx, 0.5 * m * r * r);
      break;
    }
    case ShapeKind::mesh: d.setOnes(); break;  // from the mesh instead
  }
  return d.asDiagonal();
}

/// Moves an inertia tensor from the centroid to a point offset by `c` (parallel axis theorem).
Eigen::Matrix3d shifted_inertia(const Eigen::Matrix3d& I_centroid, double m,
                                const Eigen::Vector3d& c) {
  return I_centroid + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

}  // namespace

Eigen::Vector3d support_point_O(const BulletObjectShape& shape, const Eigen::Vector3d& dir_O) {
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_h = -std::numeric_limits<double>::infinity();
  for (const auto& child : shape.children) {
    // Every child is convex (box, sphere, cylinder or hull), in frame O.
    const auto* convex = static_cast<const btConvexShape*>(child.get());
    const btVector3 p = convex->localGetSupportingVertex(to_bt(dir_O));
    const Eigen::Vector3d q(p.x(), p.y(), p.z());
    const double h = q.dot(dir_O);
    if (h > best_h) {
      best_h = h;
      best = q;
    }
  }
  return best;
}

BulletObjectShape build_object_shape(const ObjectSpec& spec, double margin_m) {
  BulletObjectShape out;
  Eigen::Matrix3d I_centroid_O = Eigen::Matrix3d::Identity();  // about the centroid, O axes
  Eigen::Vector3d centroid_O = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extent_O = Eigen::Vector3d::Zero();
  std::unique_ptr<btCollisionShape> primitive;
  switch (spec.shape) {
    case ShapeKind::box: {
      primitive = std::make_unique<btBoxShape>(to_bt(spec.size_m * 0.5));
      half_extent_O = spec.size_m * 0.5;
      out.volume_m3 = spec.size_m.prod();
      break;
    }
    case ShapeKind::sphere: {
      const double r = spec.size_m[0];
      primitive = std::make_unique<btSphereShape>(r);
      half_extent_O = Eigen::Vector3d::Constant(r);
      out.volume_m3 = 4.0 / 3.0 * std::numbers::pi * r * r * r;
      break;
    }
    case ShapeKind::cylinder: {
      const double r = spec.size_m[0];
      const double h = spec.size_m[2];
      primitive = std::make_unique<btCylinderShapeZ>(btVector3(r, r, 0.5 * h));
      half_extent_O = Eigen::Vector3d(r, r, 0.5 * h);
      out.volume_m3 = std::numbers::pi * r * r * h;
      break;
    }
    case ShapeKind::mesh: break;
  }
  if (primitive) {
    I_centroid_O = primitive_inertia(spec);
    // A sphere's margin is its radius; every other primitive gets the world's margin.
    if (spec.shape != ShapeKind::sphere) primitive->setMargin(margin_m);
    out.children.push_back(std::move(primitive));
  } else {
    const std::shared_ptr<const PreparedMesh> prepared =
        spec.prepared_mesh ? spec.prepared_mesh : prepare_mesh(spec);
    const MassProperties& unit = prepared->unit_mass;
    out.volume_m3 = unit.volume_m3;
    centroid_O = unit.com_m;
    half_extent_O = prepared->half_extent_O;
    I_centroid_O = spec.mass_kg * unit.inertia_com_kgm2;
    out.surface_points_O = prepared->mesh.vertices_m;
    out.triangles = prepared->mesh.triangles.size();
    out.rest_normal_O = prepared->rest_normal_O;
    const auto& hulls = prepared->hulls;
    for (const auto& points : hulls) {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Eigen::Vector3d& p : points) hull->addPoint(to_bt(p), false);
      hull->recalcLocalAabb();
      hull->setMargin(margin_m);
      hull->initializePolyhedralFeatures();
      out.children.push_back(std::move(hull));
    }
  }

  // Principal body frame: centre of mass = centroid + card offset; inertia about it.
  const Eigen::Vector3d offset_O = spec.com_offset_O(half_extent_O);
  const Eigen::Vector3d com_O = centroid_O + offset_O;
  const Eigen::Matrix3d I_com_O = shifted_inertia(I_centroid_O, spec.mass_kg, offset_O);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I_com_O);
  Eigen::Matrix3d R_O_B = eig.eigenvectors();
  if (R_O_B.determinant() < 0.0) R_O_B.col(2) *= -1.0;
  out.principal_inertia_kgm2 = eig.eigenvalues();
  out.T_O_B.linear() = R_O_B;
  out.T_O_B.translation() = com_O;

  out.compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
  const btTransform T_B_O = to_bt(out.T_O_B.inverse());
  for (const auto& child : out.children) out.compound->addChildShape(T_B_O, child.get());
  out.compound->setMargin(margin_m);
  return out;
}

}  // namespace griplab::engine
