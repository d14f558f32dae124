#include "engine/triangle_mesh.h"

namespace griplab::engine {

Eigen::Vector3d TriangleMesh::min_corner_m() const {
  if (vertices_m.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d corner = vertices_m.front();
  for (const Eigen::Vector3d& v : vertices_m) corner = corner.cwiseMin(v);
  return corner;
}

Eigen::Vector3d TriangleMesh::max_corner_m() const {
  if (vertices_m.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d corner = vertices_m.front();
  for (const Eigen::Vector3d& v : vertices_m) corner = corner.cwiseMax(v);
  return corner;
}

}  // namespace griplab::engine
