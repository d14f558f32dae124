#include "engine/prepared_mesh.h"

#include "engine/convex_decomposition.h"
#include "engine/mesh_import.h"
#include "engine/resting_face.h"

#include <limits>
#include <sstream>

namespace griplab::engine {

std::shared_ptr<const PreparedMesh> prepare_mesh(const ObjectSpec& spec) {
  auto out = std::make_shared<PreparedMesh>();
  MeshImportOptions options;
  options.scale_to_m = spec.mesh_scale_to_m;
  out->mesh = load_mesh(spec.mesh_file, options);
  out->unit_mass = compute_mass_properties(out->mesh, 1.0);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& p : out->mesh.vertices_m) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  out->half_extent_O = 0.5 * (hi - lo);
  if (spec.mesh_collision == MeshCollision::decomposition) {
    DecompositionSettings settings;
    settings.max_hull_vertices = spec.hull_max_vertices;
    for (ConvexPart& part : decompose_convex(out->mesh, settings)) {
      out->hulls.push_back(std::move(part.points_m));
    }
    return out;
  }
  out->hulls.push_back(convex_hull_points(out->mesh, spec.hull_max_vertices));
  // Keep the face the object rests on: the simplified hull drops vertices, and for a round
  // scan (fruit, balls) it then rests on a facet or edge that does not carry the centre of
  // mass, so it rolls or rocks off. The corners of the full hull's resting face (the stable
  // face nearest the mesh file's down, -z, as scanned; resting_face.h) are added to the
  // simplified hull; the simplified points lie inside the full hull, so that face is a face
  // of the collision hull too.
  const RestingFace rest = resting_face(out->mesh.vertices_m,
                                        out->unit_mass.com_m + spec.com_offset_O(out->half_extent_O),
                                        -Eigen::Vector3d::UnitZ());
  for (const Eigen::Vector3d& p : rest.support_points_m) out->hulls.back().push_back(p);
  out->rest_normal_O = rest.normal;
  return out;
}

std::string prepared_mesh_key(const ObjectSpec& spec) {
  std::ostringstream key;
  key.precision(17);
  key << spec.mesh_file.string() << '|' << spec.mesh_scale_to_m << '|'
      << static_cast<int>(spec.mesh_collision) << '|' << spec.hull_max_vertices << '|'
      << spec.com_offset_m.x() << ',' << spec.com_offset_m.y() << ',' << spec.com_offset_m.z() << '|'
      << spec.com_offset_fraction.x() << ',' << spec.com_offset_fraction.y() << ',' << spec.com_offset_fraction.z();
  return key.str();
}

}  // namespace griplab::engine
