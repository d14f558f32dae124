#include "engine/convex_decomposition.h"

#include "engine/mass_properties.h"
#include "engine/mesh_decimation.h"

#include <Eigen/Geometry>
#include <HACD/hacdHACD.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace griplab::engine {
namespace {

// HACD scales the mesh so that its bounding-box diagonal is 2 * kHacdScale, and measures
// concavity in those units.
constexpr double kHacdScale = 1000.0;
// HACD's weights for its merge cost (concavity + alpha * perimeter^2 / (4 pi area) + beta *
// volume): the values of Bullet's ConvexDecompositionDemo.
constexpr double kHacdCompacityWeight = 0.1;
constexpr double kHacdVolumeWeight = 0.0;

// Relative to the point set's size, below which points count as coplanar or inside.
constexpr double kFlatTolerance = 1e-9;

// Bullet's Extras/HACD writes a global cancel flag in Compute(), so runs are serialized.
std::mutex& hacd_mutex() {
  static std::mutex mutex;
  return mutex;
}

// Exact hull with btConvexHullComputer: vertices and faces as vertex loops.
struct ExactHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;
};

// btConvexHullComputer works on coordinates rounded to an integer grid, so its vertices can
// be some micrometres off. Each is moved back onto the nearest input point within
// kSnapWindow of the points' extent, so that a hull is made of input points.
constexpr double kSnapWindow = 1e-3;

void snap_to_inputs(std::vector<Eigen::Vector3d>& vertices,
                    const std::vector<Eigen::Vector3d>& inputs) {
  std::vector<std::size_t> by_x(inputs.size());
  for (std::size_t i = 0; i < by_x.size(); ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t a, std::size_t b) { return inputs[a].x() < inputs[b].x(); });
  Eigen::Vector3d lo = inputs.front(), hi = inputs.front();
  for (const Eigen::Vector3d& p : inputs) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double window_m = kSnapWindow * (hi - lo).norm();
  for (Eigen::Vector3d& v : vertices) {
    auto it = std::lower_bound(by_x.begin(), by_x.end(), v.x() - window_m,
                               [&](std::size_t i, double x) { return inputs[i].x() < x; });
    double best_sq = window_m * window_m;
    const Eigen::Vector3d* best = nullptr;
    for (; it != by_x.end() && inputs[*it].x() <= v.x() + window_m; ++it) {
      const double d_sq = (inputs[*it] - v).squaredNorm();
      if (d_sq <= best_sq) {
        best_sq = d_sq;
        best = &inputs[*it];
      }
    }
    if (best != nullptr) v = *best;
  }
}

ExactHull exact_hull(const std::vector<Eigen::Vector3d>& points) {
  btConvexHullComputer computer;
  computer.compute(points.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)),
                   static_cast<int>(points.size()), 0.0, 0.0);
  ExactHull hull;
  for (int v = 0; v < computer.vertices.size(); ++v) {
    const btVector3& p = computer.vertices[v];
    hull.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (int f = 0; f < computer.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    std::vector<int> loop;
    const btConvexHullComputer::Edge* edge = first;
    do {
      loop.push_back(edge->getSourceVertex());
      edge = edge->getNextEdgeOfFace();
    } while (edge != first);
    hull.faces.push_back(std::move(loop));
  }
  snap_to_inputs(hull.vertices, points);
  return hull;
}

// Outward face planes (unit normal n, offset d: n.x <= d inside) of the hull of `points`.
std::vector<std::pair<Eigen::Vector3d, double>> face_planes(const std::vector<Eigen::Vector3d>& points) {
  const ExactHull hull = exact_hull(points);
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : hull.vertices) centroid += v;
  centroid /= static_cast<double>(hull.vertices.size());
  for (const std::vector<int>& loop : hull.faces) {
    const Eigen::Vector3d& a = hull.vertices[loop[0]];
    Eigen::Vector3d n = Eigen::Vector3d::Zero();  // Newell's normal of the planar polygon
    for (std::size_t k = 0; k < loop.size(); ++k) {
      n += hull.vertices[loop[k]].cross(hull.vertices[loop[(k + 1) % loop.size()]]);
    }
    if (n.norm() == 0.0) continue;
    n.normalize();
    if (n.dot(a - centroid) < 0.0) n = -n;
    planes.emplace_back(n, n.dot(a));
  }
  return planes;
}

// Index of the point farthest from the subspace through the chosen points (a point, line or
// plane), and that distance.
std::pair<std::size_t, double> farthest_from(const std::vector<Eigen::Vector3d>& points,
                                             const std::vector<std::size_t>& chosen) {
  const Eigen::Vector3d& o = points[chosen[0]];
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (chosen.size() >= 2) u = (points[chosen[1]] - o).normalized();
  if (chosen.size() >= 3) n = u.cross(points[chosen[2]] - o).normalized();
  std::pair<std::size_t, double> best{0, -1.0};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d d = points[i] - o;
    const double distance = chosen.size() >= 3   ? std::abs(n.dot(d))
                            : chosen.size() == 2 ? (d - u.dot(d) * u).norm()
                                                 : d.norm();
    if (distance > best.second) best = {i, distance};
  }
  return best;
}

// At most `max_vertices` of the hull vertices `points`, grown from a large tetrahedron by
// repeatedly adding the point farthest outside the hull of those chosen so far (the greedy
// simplification of incremental hull algorithms). Throws if the points are flat.
std::vector<Eigen::Vector3d> limit_vertices(const std::vector<Eigen::Vector3d>& points,
                                            std::size_t max_vertices) {
  std::vector<std::size_t> chosen = {0};
  chosen[0] = farthest_from(points, chosen).first;  // an extreme point
  double size_m = 0.0;
  while (chosen.size() < 4) {
    const auto [index, distance] = farthest_from(points, chosen);
    if (chosen.size() == 1) size_m = distance;
    if (!(distance > kFlatTolerance * size_m)) {
      throw std::invalid_argument("convex hull: the " + std::to_string(points.size()) +
                                  " points are flat (they span no volume)");
    }
    chosen.push_back(index);
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i : chosen) out.push_back(points[i]);
  if (points.size() <= max_vertices) return points;
  while (out.size() < max_vertices) {
    const auto planes = face_planes(out);
    std::pair<std::size_t, double> best{0, 0.0};
    for (std::size_t i = 0; i < points.size(); ++i) {
      double outside_m = -std::numeric_limits<double>::infinity();
      for (const auto& [n, d] : planes) outside_m = std::max(outside_m, n.dot(points[i]) - d);
      if (outside_m > best.second) best = {i, outside_m};
    }
    if (!(best.second > kFlatTolerance * size_m)) break;  // all points are (nearly) inside
    out.push_back(points[best.first]);
  }
  return out;
}

double diagonal_m(const TriangleMesh& mesh) {
  return (mesh.max_corner_m() - mesh.min_corner_m()).norm();
}

// One HACD run; `min_clusters` and `concavity` (in HACD units) stop the merging, whichever
// is reached first.
std::vector<ConvexPart> run_hacd(const TriangleMesh& mesh, std::size_t min_clusters,
                                 double concavity, int max_hull_vertices) {
  // HACD normalizes the points in place, so it gets its own copies.
  std::vector<HACD::Vec3<HACD::Real>> points;
  points.reserve(mesh.vertices_m.size());
  for (const Eigen::Vector3d& p : mesh.vertices_m) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<HACD::Vec3<long>> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);

  const std::lock_guard<std::mutex> lock(hacd_mutex());
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  hacd.SetScaleFactor(kHacdScale);
  hacd.SetCompacityWeight(kHacdCompacityWeight);
  hacd.SetVolumeWeight(kHacdVolumeWeight);
  hacd.SetNClusters(min_clusters);
  hacd.SetConcavity(concavity);
  hacd.SetNVerticesPerCH(static_cast<std::size_t>(max_hull_vertices));
  // The opposite side of a thin wall counts towards concavity, so a cluster cannot swallow
  // the inside of a cup.
  hacd.SetAddExtraDistPoints(std::getenv("HACD_NOEXTRA") == nullptr);
  hacd.SetAddNeighboursDistPoints(false);
  hacd.SetAddFacesPoints(false);
  if (!hacd.Compute()) throw std::invalid_argument("decompose_convex: HACD failed");

  std::vector<ConvexPart> parts;
  for (std::size_t c = 0; c < hacd.GetNClusters(); ++c) {
    std::vector<HACD::Vec3<HACD::Real>> hull_points(hacd.GetNPointsCH(c));
    std::vector<HACD::Vec3<long>> hull_triangles(hacd.GetNTrianglesCH(c));
    hacd.GetCH(c, hull_points.data(), hull_triangles.data());
    ConvexPart part;
    for (const auto& p : hull_points) part.points_m.emplace_back(p.X(), p.Y(), p.Z());
    parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace

void DecompositionSettings::validate() const {
  std::string problems;
  auto add = [&problems](const std::string& p) { problems += (problems.empty() ? "" : "; ") + p; };
  if (max_parts < 1) add("max_parts = " + std::to_string(max_parts) + " (expected >= 1)");
  if (!(max_concavity_m > 0.0 && max_concavity_m < std::numeric_limits<double>::infinity())) {
    add("max_concavity_m = " + std::to_string(max_concavity_m) + " (expected > 0)");
  }
  if (max_hull_vertices < 4) {
    add("max_hull_vertices = " + std::to_string(max_hull_vertices) + " (expected >= 4)");
  }
  if (decimated_triangles != 0 && decimated_triangles < 4) {
    add("decimated_triangles = " + std::to_string(decimated_triangles) +
        " (expected 0 or >= 4)");
  }
  if (!problems.empty()) throw std::invalid_argument("DecompositionSettings: " + problems);
}

std::vector<Eigen::Vector3d> convex_hull_points(const TriangleMesh& mesh, int max_vertices) {
  if (max_vertices < 4) {
    throw std::invalid_argument("convex_hull_points: max_vertices = " +
                                std::to_string(max_vertices) + " (expected >= 4)");
  }
  if (mesh.vertices_m.size() < 4) {
    throw std::invalid_argument("convex_hull_points: the mesh has " +
                                std::to_string(mesh.vertices_m.size()) +
                                " vertices (expected >= 4)");
  }
  return limit_vertices(exact_hull(mesh.vertices_m).vertices,
                        static_cast<std::size_t>(max_vertices));
}

std::vector<ConvexPart> decompose_convex(const TriangleMesh& mesh,
                                         const DecompositionSettings& settings) {
  settings.validate();
  if (mesh.triangles.empty()) {
    throw std::invalid_argument("decompose_convex: the mesh has no triangles");
  }
  const bool decimate = settings.decimated_triangles > 0 &&
                        mesh.triangles.size() > static_cast<std::size_t>(settings.decimated_triangles);
  const TriangleMesh input =
      decimate ? decimate_mesh(mesh, static_cast<std::size_t>(settings.decimated_triangles))
               : mesh;
  const double concavity = settings.max_concavity_m * 2.0 * kHacdScale / diagonal_m(input);
  std::vector<ConvexPart> parts = run_hacd(input, 1, concavity, settings.max_hull_vertices);
  if (std::getenv("HACD_DEBUG")) fprintf(stderr, "first run %zu clusters\n", parts.size());
  if (parts.size() > static_cast<std::size_t>(settings.max_parts)) {
    // HACD's merge order does not depend on its thresholds, so this run continues the same
    // merges past the concavity bound until max_parts clusters are left.
    parts = run_hacd(input, static_cast<std::size_t>(settings.max_parts),
                     std::numeric_limits<double>::max(), settings.max_hull_vertices);
  }
  return parts;
}

TriangleMesh convex_hull_mesh(const std::vector<Eigen::Vector3d>& points_m) {
  if (points_m.size() < 4) {
    throw std::invalid_argument("convex_hull_mesh: " + std::to_string(points_m.size()) +
                                " points (expected >= 4)");
  }
  const ExactHull hull = exact_hull(points_m);
  if (hull.vertices.size() < 4) {
    throw std::invalid_argument("convex_hull_mesh: the points are flat (hull of " +
                                std::to_string(hull.vertices.size()) + " vertices)");
  }
  TriangleMesh mesh;
  mesh.vertices_m = hull.vertices;
  for (const std::vector<int>& loop : hull.faces) {  // fan-triangulate each planar face
    for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
      mesh.triangles.push_back({static_cast<std::uint32_t>(loop[0]),
                                static_cast<std::uint32_t>(loop[k]),
                                static_cast<std::uint32_t>(loop[k + 1])});
    }
  }
  if (signed_volume_m3(mesh) < 0.0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  return mesh;
}

bool convex_hull_contains(const TriangleMesh& hull, const Eigen::Vector3d& p_m, double margin_m) {
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices_m[t[0]];
    const Eigen::Vector3d n = (hull.vertices_m[t[1]] - a).cross(hull.vertices_m[t[2]] - a);
    const double length = n.norm();
    if (length == 0.0) continue;
    if (n.dot(p_m - a) / length > margin_m) return false;
  }
  return true;
}

}  // namespace griplab::engine
