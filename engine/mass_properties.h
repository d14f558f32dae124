#pragma once
// Mass properties of a closed triangle mesh of uniform density.
//
// Exact for the polyhedron the mesh bounds: each triangle (a, b, c) and a reference point r
// span a signed tetrahedron, and the volume integrals of 1, x and x x^T over the solid are the
// sums of the tetrahedra's closed-form integrals (divergence theorem; the covariance form of
// J. Blow and A. Binstock, "How to find the inertia tensor (or other mass properties) of a
// 3D solid body represented by a triangle mesh", 2004, equivalent to B. Mirtich, "Fast and
// accurate computation of polyhedral mass properties", J. Graphics Tools 1(2), 1996).

#include "engine/triangle_mesh.h"

#include <Eigen/Core>

namespace griplab::engine {

struct MassProperties {
  double mass_kg = 0.0;
  double volume_m3 = 0.0;
  /// Centre of mass (the centroid, for uniform density) in the mesh frame M [m].
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  /// Inertia tensor about the centre of mass, in mesh axes [kg m^2].
  Eigen::Matrix3d inertia_com_kgm2 = Eigen::Matrix3d::Zero();
  /// Principal moments of `inertia_com_kgm2`, ascending [kg m^2].
  Eigen::Vector3d principal_moments_kgm2 = Eigen::Vector3d::Zero();
  /// Columns are the principal axes in mesh axes, in the order of the moments; a rotation
  /// (det = +1), so inertia_com_kgm2 = R diag(moments) R^T with R = principal_axes_M.
  Eigen::Matrix3d principal_axes_M = Eigen::Matrix3d::Identity();
};

/// Signed volume enclosed by a closed mesh [m^3]: positive for outward winding.
[[nodiscard]] double signed_volume_m3(const TriangleMesh& mesh);

/// Mass properties of the solid bounded by `mesh` with total mass `mass_kg`.
/// Throws std::invalid_argument unless `mass_kg` is positive and finite, and
/// griplab::InputError when the mesh is not closed or encloses no positive volume
/// (inside out or flat).
[[nodiscard]] MassProperties compute_mass_properties(const TriangleMesh& mesh, double mass_kg);

}  // namespace griplab::engine
