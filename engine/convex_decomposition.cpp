#include "engine/convex_decomposition.h"

#include "engine/mass_properties.h"
#include "engine/mesh_decimation.h"

#include <HACD/hacdHACD.h>
#include <LinearMath/btConvexHullComputer.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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
// Fan triangles of a hull face whose corner angle has a smaller sine are slivers; their
// normals are not used by convex_hull_contains.
constexpr double kSliverSine = 1e-6;
// A cluster whose hull has more than this times its surface area is split (bridges_a_gap).
constexpr double kMaxHullToSurfaceArea = 3.0;
// Thickness of the slab made of a planar cluster, as a fraction of max_concavity_m.
constexpr double kFlatPartThickness = 0.5;
// Vertex limit for HACD's own cluster hulls, which are not used.
constexpr std::size_t kHacdHullVertices = 8;

// Bullet's Extras/HACD writes a global cancel flag in Compute(), so runs are serialized.
std::mutex& hacd_mutex() {
  static std::mutex mutex;
  return mutex;
}

// The convex hull by btConvexHullComputer: vertices and faces as vertex loops. Bullet rounds
// the coordinates to a grid of 10216 steps along each axis of the points' bounding box, so
// the vertices lie within about 1e-4 of the box size of input points (micrometres for an
// object), in exchange for a consistent hull.
struct BulletHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;
};

BulletHull bullet_hull(const std::vector<Eigen::Vector3d>& points) {
  btConvexHullComputer computer;
  computer.compute(points.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)),
                   static_cast<int>(points.size()), 0.0, 0.0);
  BulletHull hull;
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
  return hull;
}

// Outward face planes (unit normal n, offset d: n.x <= d inside) of the hull of `points`.
std::vector<std::pair<Eigen::Vector3d, double>> face_planes(
    const std::vector<Eigen::Vector3d>& points) {
  const BulletHull hull = bullet_hull(points);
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

// Indices of four points spanning a large tetrahedron (an extreme point, the farthest from
// it, the farthest from their line, the farthest from their plane), and the size scale;
// fewer than four if the points are flat.
std::pair<std::vector<std::size_t>, double> initial_simplex(
    const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::size_t> chosen = {0};
  chosen[0] = farthest_from(points, chosen).first;
  double size_m = 0.0;
  while (chosen.size() < 4) {
    const auto [index, distance] = farthest_from(points, chosen);
    if (chosen.size() == 1) size_m = distance;
    if (!(distance > kFlatTolerance * size_m)) break;
    chosen.push_back(index);
  }
  return {chosen, size_m};
}

bool is_flat(const std::vector<Eigen::Vector3d>& points) {
  return points.size() < 4 || initial_simplex(points).first.size() < 4;
}

// At most `max_vertices` of the hull vertices `points`, grown from a large tetrahedron by
// repeatedly adding the point farthest outside the hull of those chosen so far (the greedy
// simplification of incremental hull algorithms). Throws if the points are flat.
std::vector<Eigen::Vector3d> limit_vertices(const std::vector<Eigen::Vector3d>& points,
                                            std::size_t max_vertices) {
  const auto [chosen, size_m] = initial_simplex(points);
  if (chosen.size() < 4) {
    throw std::invalid_argument("convex hull: the " + std::to_string(points.size()) +
                                " points are flat (they span no volume)");
  }
  if (points.size() <= max_vertices) return points;
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i : chosen) out.push_back(points[i]);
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

// One HACD run: the triangles of each cluster. `min_clusters` and `concavity` (in HACD
// units) stop the merging, whichever is reached first.
std::vector<std::vector<std::size_t>> run_hacd(const TriangleMesh& mesh, std::size_t min_clusters,
                                               double concavity) {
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
  // HACD's own hulls are not used (its incremental hull drops points on meshes with many
  // coplanar vertices); a small limit keeps their final computation cheap.
  hacd.SetNVerticesPerCH(kHacdHullVertices);
  // The opposite side of a thin wall counts towards concavity, so a cluster cannot swallow
  // the inside of a cup.
  hacd.SetAddExtraDistPoints(true);
  hacd.SetAddNeighboursDistPoints(false);
  hacd.SetAddFacesPoints(false);
  if (!hacd.Compute()) throw std::invalid_argument("decompose_convex: HACD failed");

  std::vector<std::vector<std::size_t>> clusters(hacd.GetNClusters());
  const long* partition = hacd.GetPartition();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    clusters[static_cast<std::size_t>(partition[t])].push_back(t);
  }
  return clusters;
}

std::vector<Eigen::Vector3d> cluster_points(const TriangleMesh& mesh,
                                            const std::vector<std::size_t>& cluster) {
  std::vector<std::uint32_t> indices;
  for (std::size_t t : cluster) {
    indices.insert(indices.end(), mesh.triangles[t].begin(), mesh.triangles[t].end());
  }
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  std::vector<Eigen::Vector3d> points;
  for (std::uint32_t i : indices) points.push_back(mesh.vertices_m[i]);
  return points;
}

double triangle_area_m2(const TriangleMesh& mesh, std::size_t t) {
  const auto& [a, b, c] = mesh.triangles[t];
  return 0.5 * (mesh.vertices_m[b] - mesh.vertices_m[a])
                   .cross(mesh.vertices_m[c] - mesh.vertices_m[a])
                   .norm();
}

double hull_area_m2(const BulletHull& hull) {
  double area = 0.0;
  for (const std::vector<int>& loop : hull.faces) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();  // Newell: twice the polygon's vector area
    for (std::size_t k = 0; k < loop.size(); ++k) {
      n += hull.vertices[loop[k]].cross(hull.vertices[loop[(k + 1) % loop.size()]]);
    }
    area += 0.5 * n.norm();
  }
  return area;
}

// True if the hull of a cluster has much more surface than the cluster itself: then the hull
// bridges empty space, like the disc spanned by a cup's whole rim, which HACD's concavity
// misses when the rim is flat. A convex patch's hull has at most about twice its area
// (the patch plus the cap that closes it).
bool bridges_a_gap(const TriangleMesh& mesh, const std::vector<std::size_t>& cluster,
                   const BulletHull& hull) {
  double cluster_area_m2 = 0.0;
  for (std::size_t t : cluster) cluster_area_m2 += triangle_area_m2(mesh, t);
  return hull_area_m2(hull) > kMaxHullToSurfaceArea * cluster_area_m2;
}

// The cluster's triangles on either side of the plane through their area-weighted centroid
// across the direction in which they spread most.
std::array<std::vector<std::size_t>, 2> split_cluster(const TriangleMesh& mesh,
                                                      const std::vector<std::size_t>& cluster) {
  std::vector<Eigen::Vector3d> centroids;
  std::vector<double> weights;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (std::size_t t : cluster) {
    const auto& [a, b, c] = mesh.triangles[t];
    centroids.push_back((mesh.vertices_m[a] + mesh.vertices_m[b] + mesh.vertices_m[c]) / 3.0);
    weights.push_back(triangle_area_m2(mesh, t));
    mean += weights.back() * centroids.back();
    total += weights.back();
  }
  mean /= total;
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < centroids.size(); ++i) {
    spread += weights[i] * (centroids[i] - mean) * (centroids[i] - mean).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(spread);
  const Eigen::Vector3d axis = solver.eigenvectors().col(2);  // largest spread
  std::array<std::vector<std::size_t>, 2> halves;
  for (std::size_t i = 0; i < cluster.size(); ++i) {
    halves[axis.dot(centroids[i] - mean) < 0.0 ? 0 : 1].push_back(cluster[i]);
  }
  return halves;
}

// Appends the part of `cluster`, or the parts of its halves if its hull bridges a gap: the
// hull of the cluster's vertices, limited to `max_vertices`. A planar cluster (a flat face)
// becomes a slab, its polygon extruded by `flat_thickness_m` into the solid, so that every
// part has a volume.
void add_parts(const TriangleMesh& mesh, const std::vector<std::size_t>& cluster,
               std::size_t max_vertices, double flat_thickness_m, std::vector<ConvexPart>& parts) {
  const BulletHull hull = bullet_hull(cluster_points(mesh, cluster));
  if (cluster.size() > 1 && bridges_a_gap(mesh, cluster, hull)) {
    const auto halves = split_cluster(mesh, cluster);
    if (!halves[0].empty() && !halves[1].empty()) {
      for (const auto& half : halves) add_parts(mesh, half, max_vertices, flat_thickness_m, parts);
      return;
    }
  }
  ConvexPart part;
  if (!is_flat(hull.vertices)) {
    part.points_m = limit_vertices(hull.vertices, max_vertices);
  } else {
    Eigen::Vector3d outward = Eigen::Vector3d::Zero();
    for (std::size_t t : cluster) {
      const auto& [a, b, c] = mesh.triangles[t];
      outward +=
          (mesh.vertices_m[b] - mesh.vertices_m[a]).cross(mesh.vertices_m[c] - mesh.vertices_m[a]);
    }
    // The polygon and its copy moved inwards: a slab, simplified like any other hull.
    const Eigen::Vector3d inward = -flat_thickness_m * outward.normalized();
    std::vector<Eigen::Vector3d> slab = hull.vertices;
    for (const Eigen::Vector3d& v : hull.vertices) slab.push_back(v + inward);
    part.points_m = limit_vertices(bullet_hull(slab).vertices, max_vertices);
  }
  parts.push_back(std::move(part));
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
    add("decimated_triangles = " + std::to_string(decimated_triangles) + " (expected 0 or >= 4)");
  }
  if (!problems.empty()) throw std::invalid_argument("DecompositionSettings: " + problems);
}

std::vector<Eigen::Vector3d> convex_hull_points(const TriangleMesh& mesh, int max_vertices) {
  if (max_vertices < 4) {
    throw std::invalid_argument(
        "convex_hull_points: max_vertices = " + std::to_string(max_vertices) + " (expected >= 4)");
  }
  if (mesh.vertices_m.size() < 4) {
    throw std::invalid_argument("convex_hull_points: the mesh has " +
                                std::to_string(mesh.vertices_m.size()) +
                                " vertices (expected >= 4)");
  }
  return limit_vertices(bullet_hull(mesh.vertices_m).vertices,
                        static_cast<std::size_t>(max_vertices));
}

std::vector<ConvexPart> decompose_convex(const TriangleMesh& mesh,
                                         const DecompositionSettings& settings) {
  settings.validate();
  if (mesh.triangles.empty()) {
    throw std::invalid_argument("decompose_convex: the mesh has no triangles");
  }
  const bool decimate =
      settings.decimated_triangles > 0 &&
      mesh.triangles.size() > static_cast<std::size_t>(settings.decimated_triangles);
  const TriangleMesh input =
      decimate ? decimate_mesh(mesh, static_cast<std::size_t>(settings.decimated_triangles)) : mesh;
  const double concavity = settings.max_concavity_m * 2.0 * kHacdScale / diagonal_m(input);
  std::vector<std::vector<std::size_t>> clusters = run_hacd(input, 1, concavity);
  if (clusters.size() > static_cast<std::size_t>(settings.max_parts)) {
    // HACD's merge order does not depend on its thresholds, so this run continues the same
    // merges past the concavity bound until max_parts clusters are left.
    clusters = run_hacd(input, static_cast<std::size_t>(settings.max_parts),
                        std::numeric_limits<double>::max());
  }
  std::vector<ConvexPart> parts;
  for (const auto& cluster : clusters) {
    add_parts(input, cluster, static_cast<std::size_t>(settings.max_hull_vertices),
              kFlatPartThickness * settings.max_concavity_m, parts);
  }
  return parts;
}

TriangleMesh convex_hull_mesh(const std::vector<Eigen::Vector3d>& points_m) {
  if (points_m.size() < 4) {
    throw std::invalid_argument("convex_hull_mesh: " + std::to_string(points_m.size()) +
                                " points (expected >= 4)");
  }
  const BulletHull hull = bullet_hull(points_m);
  if (is_flat(hull.vertices)) {
    throw std::invalid_argument("convex_hull_mesh: the " + std::to_string(points_m.size()) +
                                " points are flat (they span no volume)");
  }
  TriangleMesh mesh;
  mesh.vertices_m = hull.vertices;
  for (const std::vector<int>& loop : hull.faces) {
    // Fan-triangulate each (convex, planar) face from the corner whose fan has the best worst
    // triangle: runs of nearly collinear corners then give no slivers.
    const std::size_t n = loop.size();
    auto sine = [&](int a, int b, int c) {
      const Eigen::Vector3d ab = hull.vertices[b] - hull.vertices[a];
      const Eigen::Vector3d ac = hull.vertices[c] - hull.vertices[a];
      return ab.cross(ac).norm() / (ab.norm() * ac.norm());
    };
    std::size_t apex = 0;
    double best = -1.0;
    for (std::size_t start = 0; start < n; ++start) {
      double worst = std::numeric_limits<double>::infinity();
      for (std::size_t k = 1; k + 1 < n; ++k) {
        worst =
            std::min(worst, sine(loop[start], loop[(start + k) % n], loop[(start + k + 1) % n]));
      }
      if (worst > best) {
        best = worst;
        apex = start;
      }
    }
    for (std::size_t k = 1; k + 1 < n; ++k) {
      mesh.triangles.push_back({static_cast<std::uint32_t>(loop[apex]),
                                static_cast<std::uint32_t>(loop[(apex + k) % n]),
                                static_cast<std::uint32_t>(loop[(apex + k + 1) % n])});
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
    const Eigen::Vector3d ab = hull.vertices_m[t[1]] - a;
    const Eigen::Vector3d ac = hull.vertices_m[t[2]] - a;
    const Eigen::Vector3d n = ab.cross(ac);
    const double length = n.norm();
    if (length <= kSliverSine * ab.norm() * ac.norm()) continue;  // its plane is ill-defined
    if (n.dot(p_m - a) / length > margin_m) return false;
  }
  return true;
}

}  // namespace griplab::engine
