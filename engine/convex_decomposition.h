#pragma once
// Convex approximations of a triangle mesh, for collision shapes: one simplified convex hull,
// or an approximate convex decomposition into several hulls, so that fingers can touch the
// inner walls of a cup or the notch of an L.
//
// The decomposition is HACD (K. Mamou and F. Ghorbel, "A simple and efficient approach for 3D
// mesh approximate convex decomposition", ICIP 2009), from Bullet's Extras: it merges
// adjacent surface triangles into clusters while each cluster's surface stays within
// `max_concavity_m` of its convex hull, and returns the clusters' hulls. Large meshes are
// first simplified (mesh_decimation.h), since HACD's cost grows quickly with the triangle
// count. All outputs are plain values in the input mesh's frame.

#include "engine/triangle_mesh.h"

#include <Eigen/Core>

#include <vector>

namespace griplab::engine {

/// One convex part of a decomposition.
struct ConvexPart {
  std::vector<Eigen::Vector3d> points_m;  ///< vertices of the part's convex hull, mesh frame [m]
};

struct DecompositionSettings {
  /// Upper bound on the number of parts. When `max_concavity_m` would need more, clusters keep
  /// merging past it until this many are left.
  int max_parts = 32;
  /// How far a part's surface may lie inside its convex hull (HACD's concavity) [m].
  double max_concavity_m = 0.003;
  /// Upper bound on the vertices of each part's hull.
  int max_hull_vertices = 64;
  /// Meshes with more triangles are simplified to this many before HACD; 0 = never.
  int decimated_triangles = 2000;

  /// Throws std::invalid_argument naming every bad field.
  void validate() const;
};

/// Vertices of the convex hull of `mesh`, simplified to at most `max_vertices` of them
/// (greedily keeping the points farthest outside the hull built so far), mesh frame [m].
/// Throws std::invalid_argument if `max_vertices` < 4 or the mesh has fewer than 4 vertices
/// or is flat.
[[nodiscard]] std::vector<Eigen::Vector3d> convex_hull_points(const TriangleMesh& mesh,
                                                              int max_vertices);

/// Approximate convex decomposition of a closed mesh into at most `settings.max_parts` parts.
/// Throws std::invalid_argument on bad settings or a mesh without triangles.
[[nodiscard]] std::vector<ConvexPart> decompose_convex(const TriangleMesh& mesh,
                                                       const DecompositionSettings& settings = {});

/// The exact convex hull of `points_m` as a closed triangle mesh with outward winding.
/// Throws std::invalid_argument if the points span no volume.
[[nodiscard]] TriangleMesh convex_hull_mesh(const std::vector<Eigen::Vector3d>& points_m);

/// True if `p_m` lies inside the convex mesh `hull` (from convex_hull_mesh) or within
/// `margin_m` outside each of its face planes.
[[nodiscard]] bool convex_hull_contains(const TriangleMesh& hull, const Eigen::Vector3d& p_m,
                                        double margin_m = 0.0);

}  // namespace griplab::engine
