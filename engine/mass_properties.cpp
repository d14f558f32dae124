#include "engine/mass_properties.h"

#include "engine/input_error.h"
#include "engine/mesh_import.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace griplab::engine {
namespace {

// Volume integrals of the solid, with coordinates taken relative to a reference point.
struct Moments {
  double volume = 0.0;                               // integral of 1 dV
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // integral of x dV
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of x x^T dV (covariance)
};

// The bounding-box centre: taking coordinates relative to a point near the mesh keeps the
// sums free of cancellation when the mesh sits far from its frame's origin.
Eigen::Vector3d reference_point(const TriangleMesh& mesh) {
  return 0.5 * (mesh.min_corner_m() + mesh.max_corner_m());
}

Moments integrate(const TriangleMesh& mesh, const Eigen::Vector3d& reference) {
  Moments m;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices_m[t[0]] - reference;
    const Eigen::Vector3d b = mesh.vertices_m[t[1]] - reference;
    const Eigen::Vector3d c = mesh.vertices_m[t[2]] - reference;
    // Tetrahedron (0, a, b, c): det = 6 x its signed volume.
    const double det = a.dot(b.cross(c));
    const Eigen::Vector3d sum = a + b + c;
    m.volume += det / 6.0;
    m.first += det / 24.0 * sum;
    m.second += det / 120.0 *
                (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  return m;
}

}  // namespace

double signed_volume_m3(const TriangleMesh& mesh) {
  return integrate(mesh, reference_point(mesh)).volume;
}

MassProperties compute_mass_properties(const TriangleMesh& mesh, double mass_kg) {
  if (!(std::isfinite(mass_kg) && mass_kg > 0.0)) {
    throw std::invalid_argument("compute_mass_properties: mass_kg = " + std::to_string(mass_kg) +
                                " (expected a positive finite mass)");
  }
  if (const EdgeDefects d = find_edge_defects(mesh);
      mesh.triangles.empty() || d.boundary + d.non_manifold + d.misoriented > 0) {
    throw InputError("mass properties: the mesh (" + std::to_string(mesh.triangles.size()) +
                     " triangles) is not closed: " + std::to_string(d.boundary) + " boundary, " +
                     std::to_string(d.non_manifold) + " non-manifold, " +
                     std::to_string(d.misoriented) +
                     " inconsistently wound edge(s); expected a closed surface");
  }
  const Eigen::Vector3d reference = reference_point(mesh);
  const Moments m = integrate(mesh, reference);
  if (!(m.volume > 0.0)) {
    std::ostringstream out;
    out << "mass properties: the mesh encloses a volume of " << m.volume
        << " m^3; expected a positive volume (a solid with outward winding)";
    throw InputError(out.str());
  }

  MassProperties p;
  p.mass_kg = mass_kg;
  p.volume_m3 = m.volume;
  const Eigen::Vector3d com_from_reference = m.first / m.volume;
  p.com_m = reference + com_from_reference;
  // Parallel-axis shift of the covariance to the centre of mass, then I = tr(C) 1 - C.
  const double density_kg_m3 = mass_kg / m.volume;
  const Eigen::Matrix3d covariance_com =
      m.second - m.volume * com_from_reference * com_from_reference.transpose();
  Eigen::Matrix3d inertia =
      density_kg_m3 * (covariance_com.trace() * Eigen::Matrix3d::Identity() - covariance_com);
  p.inertia_com_kgm2 = 0.5 * (inertia + inertia.transpose());  // exactly symmetric

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(p.inertia_com_kgm2);
  p.principal_moments_kgm2 = solver.eigenvalues();
  p.principal_axes_M = solver.eigenvectors();
  if (p.principal_axes_M.determinant() < 0.0) p.principal_axes_M.col(2) *= -1.0;
  return p;
}

}  // namespace griplab::engine
