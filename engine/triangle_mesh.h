#pragma once
// A triangle mesh in metres, as imported from a file (see mesh_import.h).
//
// Triangles index into `vertices_m` with counter-clockwise winding seen from outside, so a
// closed mesh has positive signed volume.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace griplab::engine {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_m;         ///< vertex positions in the mesh frame [m]
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< vertex indices, outward CCW

  /// Axis-aligned bounds; both zero for an empty mesh.
  [[nodiscard]] Eigen::Vector3d min_corner_m() const;
  [[nodiscard]] Eigen::Vector3d max_corner_m() const;
};

}  // namespace griplab::engine
