#pragma once
// Convex approximations of a triangle mesh, for collision shapes: one simplified convex hull,
// or an approximate convex decomposition into several hulls, so that fingers can touch the
// inner walls of a cup or the notch of an L.
//
// The decomposition is HACD (K. Mamou and F. Ghorbel, "A simple and efficient approach for 3D
// mesh approximate convex decomposition", ICIP 2009), from Bullet's Extras: it merges
// adjacent surface triangles into clusters while each cluster's surface stays within
// `max_concavity_m` of its convex hull; the parts are the hulls of the clusters' vertices.
// Large meshes are first simplified (mesh_decimation.h), since HACD's cost grows quickly with
// the triangle count. The opposite side of a thin wall counts towards a cluster's concavity,
// so a cup's parts follow its wall and leave the cavity free; the same rule keeps HACD from
// merging a convex mesh into one part, so use convex_hull_points for (nearly) convex objects.
//
// Hulls come from Bullet's btConvexHullComputer, which rounds coordinates to a grid of 10216
// steps along each side of the points' bounding box: hull vertices lie within about 1e-4 of
// the box size of input points (micrometres for a hand-sized object).
//
// All outputs are plain values in the input mesh's frame.

#include "engine/triangle_mesh.h"

#include <Eigen/Core>

#include <vector>

namespace griplab::engine {

/// One convex part of a decomposition.
struct ConvexPart {
  std::vector<Eigen::Vector3d> points_m;  ///< vertices of the part's convex hull, mesh frame [m]
};

struct DecompositionSettings {
  /// Upper bound on HACD's clusters: when `max_concavity_m` would need more, clusters keep
  /// merging past it until this many are left. A cluster whose hull bridges empty space
  /// (its hull has more than 3x its surface area, like a disc over a whole flat rim) is then
  /// split in halves until it does not, which can add parts.
  int max_parts = 32;
  /// How far a part's surface may lie inside its convex hull (HACD's concavity) [m]. A
  /// planar cluster becomes a slab of half this thickness, extruded into the solid.
  double max_concavity_m = 0.003;
  /// Upper bound on the vertices of each part's hull.
  int max_hull_vertices = 64;
  /// Meshes with more triangles are simplified to this many before HACD; 0 = never.
  int decimated_triangles = 1500;

  /// Throws std::invalid_argument naming every bad field.
  void validate() const;
};

/// Vertices of the convex hull of `mesh`, simplified to at most `max_vertices` of them by
/// growing a hull from a large tetrahedron, each time adding the hull vertex farthest outside
/// the hull built so far. Mesh frame [m]. Throws std::invalid_argument if `max_vertices` < 4
/// or the mesh has fewer than 4 vertices or is flat.
[[nodiscard]] std::vector<Eigen::Vector3d> convex_hull_points(const TriangleMesh& mesh,
                                                              int max_vertices);

/// Approximate convex decomposition of a closed mesh (see DecompositionSettings for the
/// number of parts). Deterministic. Runs of HACD are serialized (it keeps global state).
/// Throws std::invalid_argument on bad settings or a mesh without triangles.
[[nodiscard]] std::vector<ConvexPart> decompose_convex(const TriangleMesh& mesh,
                                                       const DecompositionSettings& settings = {});

/// The convex hull of `points_m` as a closed triangle mesh with outward winding.
/// Throws std::invalid_argument if the points span no volume.
[[nodiscard]] TriangleMesh convex_hull_mesh(const std::vector<Eigen::Vector3d>& points_m);

/// True if `p_m` lies inside the convex mesh `hull` (from convex_hull_mesh), or at most
/// `margin_m` outside the plane of each of its faces.
[[nodiscard]] bool convex_hull_contains(const TriangleMesh& hull, const Eigen::Vector3d& p_m,
                                        double margin_m = 0.0);

}  // namespace griplab::engine
