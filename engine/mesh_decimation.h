#pragma once
// Mesh simplification by quadric-error edge collapse (M. Garland and P. S. Heckbert,
// "Surface simplification using quadric error metrics", SIGGRAPH 1997).
//
// Used to bring 16k-triangle scans down to a size that convex decomposition can handle in
// seconds. Every collapse keeps the surface a 2-manifold (link condition, no duplicate
// faces), does not fold a triangle over (normal turns by less than 90 degrees) and leaves
// boundary and non-manifold vertices in place, so a closed mesh stays closed and keeps its
// winding. A thin wall keeps both of its sides: collapses slide vertices along the surface,
// so a decimated cup is still a hollow shell.

#include "engine/triangle_mesh.h"

#include <cstddef>

namespace griplab::engine {

/// `mesh` simplified to at most `target_triangles` triangles (more only if no valid collapse
/// is left), with the vertices unused by any triangle dropped; `mesh` itself if it has at
/// most `target_triangles` already. Deterministic: the same input gives the same output.
[[nodiscard]] TriangleMesh decimate_mesh(const TriangleMesh& mesh, std::size_t target_triangles);

}  // namespace griplab::engine
