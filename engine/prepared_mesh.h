#pragma once
// A mesh object's geometry, computed once per run and shared, read-only, by every trial and
// worker: the imported triangles (kept for queries and cameras), the mass properties at
// unit mass, and the convex pieces of the collision shape. Loading, checking and decomposing
// a 10^6-triangle scan takes seconds; building the collision shape from the pieces does not.

#include "engine/mass_properties.h"
#include "engine/object_spec.h"
#include "engine/triangle_mesh.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace griplab::engine {

struct PreparedMesh {
  TriangleMesh mesh;            ///< in metres, the file's frame O
  MassProperties unit_mass;     ///< at 1 kg; inertia scales with the mass (uniform density)
  std::vector<std::vector<Eigen::Vector3d>> hulls;  ///< collision pieces' points, frame O
  /// Half of the mesh vertices' bounding box, frame O [m] (ObjectSpec::com_offset_fraction).
  Eigen::Vector3d half_extent_O = Eigen::Vector3d::Zero();
  /// Outward normal of the face the object rests on (resting_face.h); -z for decompositions.
  Eigen::Vector3d rest_normal_O = -Eigen::Vector3d::UnitZ();
};

/// Loads, checks and decomposes `spec`'s mesh (shape mesh). Throws InputError.
[[nodiscard]] std::shared_ptr<const PreparedMesh> prepare_mesh(const ObjectSpec& spec);

/// What a PreparedMesh depends on: the mesh file, its scale, the collision settings and the
/// centre-of-mass offset, metres and fractions (which picks the resting face). Specs with equal keys share one.
[[nodiscard]] std::string prepared_mesh_key(const ObjectSpec& spec);

}  // namespace griplab::engine
