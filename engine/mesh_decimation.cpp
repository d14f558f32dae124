#include "engine/mesh_decimation.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <queue>
#include <utility>
#include <vector>

namespace griplab::engine {
namespace {

using Index = std::uint32_t;
using Face = std::array<Index, 3>;

// A collapse may turn a surviving triangle's normal by at most acos(kMinNormalCosine).
constexpr double kMinNormalCosine = 0.0;
// A triangle whose doubled area falls below this fraction of its longest edge squared after a
// collapse is treated as degenerate, and the collapse is refused.
constexpr double kMinAreaRatio = 1e-6;
// The optimal collapse point is only used if it lies within this many edge lengths of the
// edge midpoint; otherwise (nearly flat quadric) the best of the ends and midpoint is used.
constexpr double kMaxTargetDistanceEdges = 1.0;

// The area-weighted sum of squared distances to the planes of the original triangles around
// a vertex (and, after collapses, around the vertices merged into it): v^T Q v with
// v = (x, y, z, 1).
using Quadric = Eigen::Matrix4d;

double quadric_error(const Quadric& q, const Eigen::Vector3d& p) {
  const Eigen::Vector4d v(p.x(), p.y(), p.z(), 1.0);
  return v.dot(q * v);
}

struct Candidate {
  double cost = 0.0;
  Index a = 0;  // survivor
  Index b = 0;  // removed
  std::uint32_t stamp_a = 0;
  std::uint32_t stamp_b = 0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
};

// Orders the heap by cost, ties by vertex indices, so the result does not depend on the
// standard library's heap implementation.
struct CostlierFirst {
  bool operator()(const Candidate& x, const Candidate& y) const {
    if (x.cost != y.cost) return x.cost > y.cost;
    if (x.a != y.a) return x.a > y.a;
    return x.b > y.b;
  }
};

class Decimator {
 public:
  explicit Decimator(const TriangleMesh& mesh)
      : position_(mesh.vertices_m),
        faces_(mesh.triangles),
        face_alive_(mesh.triangles.size(), true),
        vertex_faces_(mesh.vertices_m.size()),
        quadric_(mesh.vertices_m.size(), Quadric::Zero()),
        stamp_(mesh.vertices_m.size(), 0),
        locked_(mesh.vertices_m.size(), false),
        alive_faces_(mesh.triangles.size()) {
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      for (Index v : faces_[f]) vertex_faces_[v].push_back(static_cast<Index>(f));
      add_face_quadric(faces_[f]);
    }
    lock_irregular_vertices();
  }

  TriangleMesh run(std::size_t target_triangles) {
    for (Index v = 0; v < position_.size(); ++v) push_edges_of(v, /*only_to_higher=*/true);
    while (alive_faces_ > target_triangles && !heap_.empty()) {
      const Candidate c = heap_.top();
      heap_.pop();
      if (stamp_[c.a] != c.stamp_a || stamp_[c.b] != c.stamp_b) continue;  // stale
      if (!can_collapse(c.a, c.b, c.target)) continue;
      collapse(c.a, c.b, c.target);
      push_edges_of(c.a, /*only_to_higher=*/false);
    }
    return compacted();
  }

 private:
  void add_face_quadric(const Face& f) {
    const Eigen::Vector3d& p0 = position_[f[0]];
    const Eigen::Vector3d n2a = (position_[f[1]] - p0).cross(position_[f[2]] - p0);
    const double doubled_area = n2a.norm();
    if (doubled_area == 0.0) return;
    const Eigen::Vector3d n = n2a / doubled_area;
    const Eigen::Vector4d plane(n.x(), n.y(), n.z(), -n.dot(p0));
    const Quadric k = 0.5 * doubled_area * plane * plane.transpose();  // area weighted
    for (Index v : f) quadric_[v] += k;
  }

  // Vertices on boundary or non-manifold edges stay where they are.
  void lock_irregular_vertices() {
    std::map<std::pair<Index, Index>, int> uses;
    for (const Face& f : faces_) {
      for (int k = 0; k < 3; ++k) ++uses[std::minmax(f[k], f[(k + 1) % 3])];
    }
    for (const auto& [edge, count] : uses) {
      if (count != 2) locked_[edge.first] = locked_[edge.second] = true;
    }
  }

  std::vector<Index> neighbours(Index v) const {
    std::vector<Index> out;
    for (Index f : vertex_faces_[v]) {
      for (Index w : faces_[f]) {
        if (w != v) out.push_back(w);
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // Queues the collapse of every edge (v, w); with `only_to_higher`, only those with w > v
  // (the initial pass, which would otherwise queue every edge twice).
  void push_edges_of(Index v, bool only_to_higher) {
    for (Index w : neighbours(v)) {
      if ((only_to_higher && w < v) || (locked_[v] && locked_[w])) continue;
      // Collapse towards the locked end, or into the lower index (a fixed, symmetric choice).
      const bool keep_v = locked_[v] || (!locked_[w] && v < w);
      push_candidate(keep_v ? v : w, keep_v ? w : v);
    }
  }

  void push_candidate(Index a, Index b) {
    const Quadric q = quadric_[a] + quadric_[b];
    Candidate c;
    c.a = a;
    c.b = b;
    c.stamp_a = stamp_[a];
    c.stamp_b = stamp_[b];
    if (locked_[a]) {
      c.target = position_[a];
    } else {
      c.target = best_target(q, position_[a], position_[b]);
    }
    c.cost = quadric_error(q, c.target);
    heap_.push(c);
  }

  static Eigen::Vector3d best_target(const Quadric& q, const Eigen::Vector3d& pa,
                                     const Eigen::Vector3d& pb) {
    const Eigen::Vector3d mid = 0.5 * (pa + pb);
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(q.topLeftCorner<3, 3>());
    if (lu.isInvertible()) {
      const Eigen::Vector3d optimal = lu.solve(-q.topRightCorner<3, 1>());
      if ((optimal - mid).norm() <= kMaxTargetDistanceEdges * (pb - pa).norm()) return optimal;
    }
    Eigen::Vector3d best = mid;
    for (const Eigen::Vector3d& p : {pa, pb}) {
      if (quadric_error(q, p) < quadric_error(q, best)) best = p;
    }
    return best;
  }

  static Eigen::Vector3d doubled_normal(const std::array<Eigen::Vector3d, 3>& p) {
    return (p[1] - p[0]).cross(p[2] - p[0]);
  }

  bool can_collapse(Index a, Index b, const Eigen::Vector3d& target) const {
    // Link condition: the common neighbours of a and b are exactly the apexes of the two
    // triangles on edge (a, b); otherwise the collapse pinches the surface.
    const std::vector<Index> na = neighbours(a);
    const std::vector<Index> nb = neighbours(b);
    std::vector<Index> common;
    std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
    int shared_faces = 0;
    for (Index f : vertex_faces_[a]) {
      const Face& face = faces_[f];
      if (std::find(face.begin(), face.end(), b) != face.end()) ++shared_faces;
    }
    if (shared_faces != 2 || common.size() != 2) return false;

    // Surviving triangles around a and b must not fold over, degenerate or duplicate one
    // another (which happens when a tetrahedron-like part would collapse flat).
    std::vector<Face> after;
    for (Index v : {a, b}) {
      for (Index f : vertex_faces_[v]) {
        const Face& face = faces_[f];
        const bool has_a = std::find(face.begin(), face.end(), a) != face.end();
        const bool has_b = std::find(face.begin(), face.end(), b) != face.end();
        if (has_a && has_b) continue;   // removed by the collapse
        if (v == a && has_b) continue;  // visited from b
        std::array<Eigen::Vector3d, 3> before_p;
        std::array<Eigen::Vector3d, 3> after_p;
        Face renamed = face;
        for (int k = 0; k < 3; ++k) {
          before_p[k] = position_[face[k]];
          after_p[k] = (face[k] == a || face[k] == b) ? target : position_[face[k]];
          if (renamed[k] == b) renamed[k] = a;
        }
        const Eigen::Vector3d n_before = doubled_normal(before_p);
        const Eigen::Vector3d n_after = doubled_normal(after_p);
        const double longest_sq = std::max({(after_p[1] - after_p[0]).squaredNorm(),
                                            (after_p[2] - after_p[1]).squaredNorm(),
                                            (after_p[0] - after_p[2]).squaredNorm()});
        if (n_after.norm() <= kMinAreaRatio * longest_sq) return false;
        if (n_before.dot(n_after) <= kMinNormalCosine * n_before.norm() * n_after.norm()) {
          return false;
        }
        std::sort(renamed.begin(), renamed.end());
        after.push_back(renamed);
      }
    }
    std::sort(after.begin(), after.end());
    return std::adjacent_find(after.begin(), after.end()) == after.end();
  }

  void collapse(Index a, Index b, const Eigen::Vector3d& target) {
    for (Index f : vertex_faces_[b]) {
      Face& face = faces_[f];
      if (std::find(face.begin(), face.end(), a) != face.end()) {
        face_alive_[f] = false;
        --alive_faces_;
        for (Index v : face) {
          if (v == b) continue;
          auto& list = vertex_faces_[v];
          list.erase(std::remove(list.begin(), list.end(), f), list.end());
        }
      } else {
        std::replace(face.begin(), face.end(), b, a);
        vertex_faces_[a].push_back(f);
      }
    }
    vertex_faces_[b].clear();
    position_[a] = target;
    quadric_[a] += quadric_[b];
    ++stamp_[a];
    ++stamp_[b];  // every candidate that still names b is stale
  }

  TriangleMesh compacted() const {
    constexpr Index kUnused = std::numeric_limits<Index>::max();
    std::vector<Index> new_index(position_.size(), kUnused);
    TriangleMesh out;
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      if (!face_alive_[f]) continue;
      Face face = faces_[f];
      for (Index& v : face) {
        if (new_index[v] == kUnused) {
          new_index[v] = static_cast<Index>(out.vertices_m.size());
          out.vertices_m.push_back(position_[v]);
        }
        v = new_index[v];
      }
      out.triangles.push_back(face);
    }
    return out;
  }

  std::vector<Eigen::Vector3d> position_;
  std::vector<Face> faces_;
  std::vector<bool> face_alive_;
  std::vector<std::vector<Index>> vertex_faces_;
  std::vector<Quadric> quadric_;
  std::vector<std::uint32_t> stamp_;
  std::vector<bool> locked_;
  std::size_t alive_faces_;
  std::priority_queue<Candidate, std::vector<Candidate>, CostlierFirst> heap_;
};

}  // namespace

TriangleMesh decimate_mesh(const TriangleMesh& mesh, std::size_t target_triangles) {
  if (mesh.triangles.size() <= target_triangles) return mesh;
  return Decimator(mesh).run(target_triangles);
}

}  // namespace griplab::engine
