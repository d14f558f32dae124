#include "engine/resting_face.h"

#include "engine/convex_decomposition.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace griplab::engine {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Indices of the convex hull of `p`, counter-clockwise (Andrew's monotone chain); collinear
/// points are dropped.
std::vector<int> hull_2d(const std::vector<Eigen::Vector2d>& p) {
  std::vector<int> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y());
  });
  if (order.size() < 3) return order;
  std::vector<int> h(2 * order.size());
  std::size_t k = 0;
  for (int i : order) {  // lower chain
    while (k >= 2 && cross2(p[h[k - 1]] - p[h[k - 2]], p[i] - p[h[k - 2]]) <= 0.0) --k;
    h[k++] = i;
  }
  for (std::size_t j = order.size() - 1, lower = k + 1; j-- > 0;) {  // upper chain
    const int i = order[j];
    while (k >= lower && cross2(p[h[k - 1]] - p[h[k - 2]], p[i] - p[h[k - 2]]) <= 0.0) --k;
    h[k++] = i;
  }
  h.resize(k - 1);  // the last point repeats the first
  return h;
}

}  // namespace

Eigen::Matrix3d levelling_rotation(const Eigen::Vector3d& normal) {
  return Eigen::Quaterniond::FromTwoVectors(normal, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

RestingFace resting_face(const std::vector<Eigen::Vector3d>& points_m, const Eigen::Vector3d& com_m,
                         const Eigen::Vector3d& down, const RestingFaceSettings& settings) {
  const TriangleMesh hull = convex_hull_mesh(points_m);
  const std::vector<Eigen::Vector3d>& v = hull.vertices_m;

  RestingFace best;
  bool best_stable = false;
  double best_alignment = -std::numeric_limits<double>::infinity();
  best.stability_margin_m = -std::numeric_limits<double>::infinity();

  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d raw = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    if (!(raw.norm() > 0.0)) continue;
    const Eigen::Vector3d n = raw.normalized();
    const double alignment = n.dot(down);
    const bool could_improve = !best_stable || alignment > best_alignment;
    if (!could_improve) continue;

    // Support polygon in the face plane, in 2D coordinates (u, w).
    const Eigen::Vector3d u = (v[t[1]] - v[t[0]]).normalized();
    const Eigen::Vector3d w = n.cross(u);
    const double plane = n.dot(v[t[0]]);
    std::vector<Eigen::Vector3d> on_plane;
    std::vector<Eigen::Vector2d> flat;
    for (const Eigen::Vector3d& p : v) {
      if (plane - n.dot(p) <= settings.coplanar_tolerance_m) {
        on_plane.push_back(p);
        flat.emplace_back(u.dot(p), w.dot(p));
      }
    }
    const std::vector<int> polygon = hull_2d(flat);
    if (polygon.size() < 3) continue;
    const Eigen::Vector2d q(u.dot(com_m), w.dot(com_m));
    double margin = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d& a = flat[polygon[i]];
      const Eigen::Vector2d& b = flat[polygon[(i + 1) % polygon.size()]];
      margin = std::min(margin, cross2(b - a, q - a) / (b - a).norm());
    }
    const bool stable = margin >= settings.min_stability_margin_m;
    const bool better = stable ? (!best_stable || alignment > best_alignment)
                               : (!best_stable && margin > best.stability_margin_m);
    if (!better) continue;
    best_stable = stable;
    best_alignment = alignment;
    best.normal = n;
    best.stability_margin_m = margin;
    best.support_points_m.clear();
    for (int i : polygon) best.support_points_m.push_back(on_plane[i]);
  }
  return best;
}

}  // namespace griplab::engine
