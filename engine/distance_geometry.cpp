#include "engine/distance_geometry.h"

#include "engine/prepared_mesh.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>

namespace griplab::engine {

struct DistanceGeometry::Impl {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
};

namespace {

std::shared_ptr<fcl::CollisionGeometryd> mesh_geometry(const ObjectSpec& spec) {
  const std::shared_ptr<const PreparedMesh> prepared =
      spec.prepared_mesh ? spec.prepared_mesh : prepare_mesh(spec);
  const TriangleMesh& mesh = prepared->mesh;
  std::vector<fcl::Vector3d> points(mesh.vertices_m.begin(), mesh.vertices_m.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

}  // namespace

DistanceGeometry::DistanceGeometry(const ObjectSpec& spec) {
  auto impl = std::make_shared<Impl>();
  const Eigen::Vector3d& s = spec.size_m;
  switch (spec.shape) {
    case ShapeKind::box: impl->geometry = std::make_shared<fcl::Boxd>(s.x(), s.y(), s.z()); break;
    case ShapeKind::sphere: impl->geometry = std::make_shared<fcl::Sphered>(s.x()); break;
    case ShapeKind::cylinder: impl->geometry = std::make_shared<fcl::Cylinderd>(s.x(), s.z()); break;
    case ShapeKind::mesh: impl->geometry = mesh_geometry(spec); break;
  }
  impl_ = std::move(impl);
}

DistanceGeometry::~DistanceGeometry() = default;
DistanceGeometry::DistanceGeometry(const DistanceGeometry&) = default;
DistanceGeometry& DistanceGeometry::operator=(const DistanceGeometry&) = default;

double distance_m(const DistanceGeometry& a, const Eigen::Isometry3d& T_W_Oa,
                  const DistanceGeometry& b, const Eigen::Isometry3d& T_W_Ob) {
  const fcl::CollisionObjectd oa(a.impl_->geometry, fcl::Transform3d(T_W_Oa.matrix()));
  const fcl::CollisionObjectd ob(b.impl_->geometry, fcl::Transform3d(T_W_Ob.matrix()));
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  return std::max(result.min_distance, 0.0);
}

}  // namespace griplab::engine
