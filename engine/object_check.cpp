#include "engine/object_check.h"

#include "engine/bullet_object_shape.h"
#include "engine/input_error.h"

#include <string>

namespace griplab::engine {

ObjectSummary check_object(const ObjectSpec& spec, double margin_m) {
  if (const auto problems = spec.validate(); !problems.empty()) throw InputError(problems.front());
  const BulletObjectShape shape = build_object_shape(spec, margin_m);
  ObjectSummary s;
  s.triangles = shape.triangles;
  s.volume_m3 = shape.volume_m3;
  s.collision_parts = static_cast<int>(shape.children.size());
  if (shape.surface_points_O.empty()) {
    s.extent_m = spec.size_m;
  } else {
    Eigen::Vector3d lo = shape.surface_points_O.front();
    Eigen::Vector3d hi = lo;
    for (const Eigen::Vector3d& p : shape.surface_points_O) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    s.extent_m = hi - lo;
  }
  // Contact margins, pad sizes and the table are set for hand-held objects.
  constexpr double kSmallest_m = 1e-3;
  constexpr double kLargest_m = 2.0;
  const double size = s.extent_m.maxCoeff();
  if (!(size >= kSmallest_m && size <= kLargest_m)) {
    throw InputError("object '" + spec.name + "'" +
                     (spec.mesh_file.empty() ? "" : " (" + spec.mesh_file.string() + ")") +
                     ": " + std::to_string(size) + " m across: expected 1 mm to 2 m (check " +
                     "object.scale, the factor from the file's units to metres)");
  }
  return s;
}

}  // namespace griplab::engine
