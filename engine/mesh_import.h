#pragma once
// Loading a triangle mesh from a file, and the checks a mesh must pass before it becomes a
// collision shape or gets mass properties.
//
// Formats: OBJ, STL (ASCII and binary), PLY, glTF 2 (.gltf, .glb) and COLLADA (.dae), read
// with assimp. Every mesh of the file is merged into one TriangleMesh, with the node
// transforms applied, and coordinates are used as written (no up-axis conversion; a COLLADA
// <unit> is applied by assimp). Vertices at bit-identical positions are welded, also across
// meshes, so a closed surface split into several meshes (materials, primitives) stays closed.

#include "engine/triangle_mesh.h"

#include <cstddef>
#include <filesystem>

namespace griplab::engine {

struct MeshImportOptions {
  /// Multiplies the file's coordinates to give metres (0.001 for a file in millimetres).
  double scale_to_m = 1.0;
  /// Reject a mesh unless it is closed (see is_closed). An accepted closed mesh with negative
  /// signed volume (inside out) is flipped, so the result always has outward winding.
  bool require_closed = true;
  /// Accepted range of the largest bounding-box side after scaling [m]; a size outside it
  /// almost always means a wrong `scale_to_m`.
  double min_extent_m = 0.002;
  double max_extent_m = 2.0;

  /// Throws std::invalid_argument naming every bad field (scale not positive and finite,
  /// extent range empty or not positive).
  void validate() const;
};

/// Edges that keep a triangle mesh from being a closed, consistently oriented surface.
/// An edge is an unordered pair of vertex indices used by at least one triangle.
struct EdgeDefects {
  std::size_t boundary = 0;      ///< edges used by exactly one triangle (holes, open rims)
  std::size_t non_manifold = 0;  ///< edges used by three or more triangles
  std::size_t misoriented = 0;   ///< two-triangle edges traversed twice in the same direction
};

[[nodiscard]] EdgeDefects find_edge_defects(const TriangleMesh& mesh);

/// True when every edge is shared by exactly two triangles that traverse it in opposite
/// directions (watertight, manifold along edges, consistently wound) and there is a triangle.
[[nodiscard]] bool is_closed(const TriangleMesh& mesh);

/// Loads `file` as one triangle mesh in metres (triangulated, welded, node transforms applied,
/// multiplied by `options.scale_to_m`).
///
/// Throws griplab::InputError, with the file path in the message, when the file is missing,
/// cannot be read or is not one of the formats above, has no triangles, has a non-finite
/// vertex, has a largest bounding-box side outside [min_extent_m, max_extent_m] (the message
/// suggests the unit the file is probably in), has degenerate (zero-area) triangles, or -
/// with `require_closed` - is not closed or encloses no volume. Throws std::invalid_argument
/// for bad `options`.
[[nodiscard]] TriangleMesh load_mesh(const std::filesystem::path& file,
                                     const MeshImportOptions& options = {});

}  // namespace griplab::engine
