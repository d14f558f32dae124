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

/// `mesh` with at most `target_triangles` triangles, or fewer collapses when no valid one is
/// left (then it has more). Returns the mesh unchanged (compacted) if it is already small
/// enough. Deterministic: the same input gives the same output. Vertices unused by any
/// triangle are dropped.
[[nodiscard]] TriangleMesh decimate_mesh(const TriangleMesh& mesh, std::size_t target_triangles);

}  // namespace griplab::engine
