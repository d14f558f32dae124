#include "engine/camera/shape_surface.h"

#include "engine/robot/bullet_convert.h"

#include <LinearMath/btConvexHullComputer.h>
#include <btBulletCollisionCommon.h>

#include <numbers>
#include <stdexcept>
#include <string>

namespace griplab::engine {
namespace {

using bt::to_eigen;

void append_hull(const btConvexHullShape& hull, const Eigen::Isometry3d& T, RayBodyGeometry& out) {
  btConvexHullComputer computer;
  const btVector3* points = hull.getUnscaledPoints();
  computer.compute(&points[0].x(), sizeof(btVector3), hull.getNumPoints(), 0.0, 0.0);
  const auto first = static_cast<int>(out.vertices_B.size());
  for (int i = 0; i < computer.vertices.size(); ++i) out.vertices_B.push_back(T * to_eigen(computer.vertices[i]));
  for (int f = 0; f < computer.faces.size(); ++f) {
    // Each face is a planar polygon, counter-clockwise from outside: fan it into triangles.
    const btConvexHullComputer::Edge* start = &computer.edges[computer.faces[f]];
    const int a = start->getSourceVertex();
    for (const btConvexHullComputer::Edge* e = start->getNextEdgeOfFace(); e->getTargetVertex() != a;
         e = e->getNextEdgeOfFace()) {
      out.triangles.push_back({first + a, first + e->getSourceVertex(), first + e->getTargetVertex()});
    }
  }
}

void append_cylinder_z(double r, double half_h, const Eigen::Isometry3d& T, RayBodyGeometry& out) {
  constexpr int kSides = 48;
  const auto first = static_cast<int>(out.vertices_B.size());
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kSides;
    for (const double z : {-half_h, half_h}) {
      out.vertices_B.push_back(T * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
    }
  }
  out.vertices_B.push_back(T * Eigen::Vector3d(0.0, 0.0, -half_h));
  out.vertices_B.push_back(T * Eigen::Vector3d(0.0, 0.0, half_h));
  const int bottom = first + 2 * kSides, top = bottom + 1;
  for (int i = 0; i < kSides; ++i) {
    const int lo = first + 2 * i, hi = lo + 1;
    const int lo2 = first + 2 * ((i + 1) % kSides), hi2 = lo2 + 1;
    out.triangles.push_back({lo, lo2, hi});
    out.triangles.push_back({hi, lo2, hi2});
    out.triangles.push_back({bottom, lo2, lo});
    out.triangles.push_back({top, hi, hi2});
  }
}

}  // namespace

void append_shape_surface(const btCollisionShape& shape, const Eigen::Isometry3d& T, RayBodyGeometry& out) {
  switch (shape.getShapeType()) {
    case BOX_SHAPE_PROXYTYPE: {
      const auto& box = static_cast<const btBoxShape&>(shape);
      out.add_box(T, 2.0 * to_eigen(box.getHalfExtentsWithMargin()));
      return;
    }
    case SPHERE_SHAPE_PROXYTYPE: {
      const auto& sphere = static_cast<const btSphereShape&>(shape);
      const Eigen::Vector3d c = T.translation();
      out.spheres_B.emplace_back(c.x(), c.y(), c.z(), sphere.getRadius());
      return;
    }
    case CYLINDER_SHAPE_PROXYTYPE: {
      const auto& cylinder = static_cast<const btCylinderShape&>(shape);
      const Eigen::Vector3d h = to_eigen(cylinder.getHalfExtentsWithMargin());
      const int up = cylinder.getUpAxis();
      Eigen::Isometry3d T_axis = T;  // the prism is built along z: turn z onto the cylinder's axis
      if (up == 0) T_axis.linear() *= Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).matrix();
      if (up == 1) T_axis.linear() *= Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX()).matrix();
      append_cylinder_z(h[(up + 1) % 3], h[up], T_axis, out);
      return;
    }
    case CONVEX_HULL_SHAPE_PROXYTYPE:
      append_hull(static_cast<const btConvexHullShape&>(shape), T, out);
      return;
    case COMPOUND_SHAPE_PROXYTYPE: {
      const auto& compound = static_cast<const btCompoundShape&>(shape);
      for (int i = 0; i < compound.getNumChildShapes(); ++i) {
        append_shape_surface(*compound.getChildShape(i), T * to_eigen(compound.getChildTransform(i)), out);
      }
      return;
    }
    case STATIC_PLANE_PROXYTYPE: {
      const auto& plane = static_cast<const btStaticPlaneShape&>(shape);
      const Eigen::Vector3d n = to_eigen(plane.getPlaneNormal());
      Eigen::Isometry3d T_plane = T;
      T_plane.linear() *= Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
      T_plane.translation() += T.linear() * (n * plane.getPlaneConstant());
      out.add_box(T_plane * Eigen::Translation3d(0.0, 0.0, -0.005), Eigen::Vector3d(4.0, 4.0, 0.01));
      return;
    }
    default:
      throw std::invalid_argument("cannot draw Bullet collision shape type " +
                                  std::to_string(shape.getShapeType()) + " (" + shape.getName() + ")");
  }
}


}  // namespace griplab::engine
