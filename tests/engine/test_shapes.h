#pragma once
// Closed triangle meshes with known geometry, built inline for the engine's mesh tests.
// All have outward counter-clockwise winding and are in metres.

#include "engine/triangle_mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace griplab::engine::test {

/// Box with full edge lengths `size_m`, centred at `centre_m`: 8 vertices, 12 triangles.
inline TriangleMesh make_box(const Eigen::Vector3d& size_m,
                             const Eigen::Vector3d& centre_m = Eigen::Vector3d::Zero()) {
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k) {  // vertex k has corner bits (x, y, z) = (k & 1, k & 2, k & 4)
    const Eigen::Vector3d corner((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 0.5 : -0.5);
    mesh.vertices_m.push_back(centre_m + corner.cwiseProduct(size_m));
  }
  mesh.triangles = {{0, 2, 3}, {0, 3, 1},   // z = -
                    {4, 5, 7}, {4, 7, 6},   // z = +
                    {0, 1, 5}, {0, 5, 4},   // y = -
                    {2, 6, 7}, {2, 7, 3},   // y = +
                    {0, 4, 6}, {0, 6, 2},   // x = -
                    {1, 3, 7}, {1, 7, 5}};  // x = +
  return mesh;
}

/// The surface of a union of cubic cells of edge `cell_m` on an nx x ny x nz grid whose
/// corner is at the origin; `filled(i, j, k)` says which cells are solid. Every cell face
/// between a solid and an empty cell becomes two triangles, so the surface is finely and
/// evenly tessellated. Solid cells must not touch along an edge or corner only.
inline TriangleMesh make_voxel_solid(int nx, int ny, int nz, double cell_m,
                                     const std::function<bool(int, int, int)>& filled) {
  auto solid = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && filled(i, j, k);
  };
  TriangleMesh mesh;
  std::map<std::array<int, 3>, std::uint32_t> index_of;
  auto vertex = [&](int i, int j, int k) {
    const auto [it, added] =
        index_of.try_emplace({i, j, k}, static_cast<std::uint32_t>(mesh.vertices_m.size()));
    if (added) mesh.vertices_m.push_back(cell_m * Eigen::Vector3d(i, j, k));
    return it->second;
  };
  // Quad with corners listed counter-clockwise as seen from outside.
  auto quad = [&](std::array<std::array<int, 3>, 4> c) {
    const std::uint32_t a = vertex(c[0][0], c[0][1], c[0][2]);
    const std::uint32_t b = vertex(c[1][0], c[1][1], c[1][2]);
    const std::uint32_t d = vertex(c[2][0], c[2][1], c[2][2]);
    const std::uint32_t e = vertex(c[3][0], c[3][1], c[3][2]);
    mesh.triangles.push_back({a, b, d});
    mesh.triangles.push_back({a, d, e});
  };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      for (int k = 0; k < nz; ++k) {
        if (!solid(i, j, k)) continue;
        if (!solid(i + 1, j, k))
          quad({{{i + 1, j, k}, {i + 1, j + 1, k}, {i + 1, j + 1, k + 1}, {i + 1, j, k + 1}}});
        if (!solid(i - 1, j, k))
          quad({{{i, j, k}, {i, j, k + 1}, {i, j + 1, k + 1}, {i, j + 1, k}}});
        if (!solid(i, j + 1, k))
          quad({{{i, j + 1, k}, {i, j + 1, k + 1}, {i + 1, j + 1, k + 1}, {i + 1, j + 1, k}}});
        if (!solid(i, j - 1, k))
          quad({{{i, j, k}, {i + 1, j, k}, {i + 1, j, k + 1}, {i, j, k + 1}}});
        if (!solid(i, j, k + 1))
          quad({{{i, j, k + 1}, {i + 1, j, k + 1}, {i + 1, j + 1, k + 1}, {i, j + 1, k + 1}}});
        if (!solid(i, j, k - 1))
          quad({{{i, j, k}, {i, j + 1, k}, {i + 1, j + 1, k}, {i + 1, j, k}}});
      }
    }
  }
  return mesh;
}

/// Icosahedron subdivided `levels` times, vertices on the sphere of `radius_m` about the
/// origin (20 * 4^levels triangles).
inline TriangleMesh make_icosphere(double radius_m, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::uint32_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto [it, added] = midpoint.try_emplace(key, static_cast<std::uint32_t>(v.size()));
      if (added) v.push_back(0.5 * (v[a] + v[b]));
      return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    for (const auto& [a, b, c] : f) {
      const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f = std::move(finer);
  }
  TriangleMesh mesh;
  for (const Eigen::Vector3d& p : v) mesh.vertices_m.push_back(radius_m * p.normalized());
  mesh.triangles = std::move(f);
  return mesh;
}

/// True if `p_m` is inside the closed mesh: the parity of crossings of a ray in a generic
/// direction (so that it misses edges and vertices of axis-aligned test meshes).
inline bool inside_closed_mesh(const TriangleMesh& mesh, const Eigen::Vector3d& p_m) {
  const Eigen::Vector3d d = Eigen::Vector3d(1.0, 0.0123, 0.0371).normalized();
  int crossings = 0;
  for (const auto& t : mesh.triangles) {  // Moeller-Trumbore
    const Eigen::Vector3d& a = mesh.vertices_m[t[0]];
    const Eigen::Vector3d e1 = mesh.vertices_m[t[1]] - a;
    const Eigen::Vector3d e2 = mesh.vertices_m[t[2]] - a;
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (det == 0.0) continue;
    const Eigen::Vector3d s = p_m - a;
    const double u = s.dot(h) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double w = d.dot(q) / det;
    if (u < 0.0 || w < 0.0 || u + w > 1.0) continue;
    if (e2.dot(q) / det > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

}  // namespace griplab::engine::test
