#include "engine/object_spec.h"

#include "engine/field_check.h"

namespace griplab::engine {

std::vector<std::string> ObjectSpec::validate() const {
  FieldCheck c("object");
  c.positive("mass_kg", mass_kg);
  c.require(mu > 0.0 && mu <= 5.0, "mu", mu, "must be in (0, 5]");
  c.require(mu_table >= 0.0 && mu_table <= 5.0, "mu_table", mu_table, "must be in [0, 5]");
  c.require(restitution >= 0.0 && restitution <= 1.0, "restitution", restitution,
            "must be in [0, 1]");
  c.positive("slip_tolerance_m", slip_tolerance_m);
  c.require(contact_radius_m == 0.0 || (contact_radius_m >= 1e-4 && contact_radius_m <= 10.0),
            "contact_radius_m", contact_radius_m, "must be 0 (derived) or in [1e-4, 10] m");
  c.require(rolling_friction_m >= 0.0 && rolling_friction_m <= 0.01, "rolling_friction_m",
            rolling_friction_m, "must be in [0, 0.01]");
  c.require(mu_kinetic < 0.0 || (mu_kinetic > 0.0 && mu_kinetic <= mu), "mu_kinetic", mu_kinetic,
            "must be in (0, mu] (or negative for mu)");
  c.positive("damage_window_s", damage_window_s);
  c.non_negative("damage_threshold_N", damage_threshold_N);
  if (damage == DamageKind::normal_force) {
    c.positive("damage_threshold_N", damage_threshold_N);
  }
  switch (shape) {
    case ShapeKind::box:
      for (int i = 0; i < 3; ++i) c.positive("size_m[" + std::to_string(i) + "]", size_m[i]);
      break;
    case ShapeKind::sphere: c.positive("size_m[0] (radius)", size_m[0]); break;
    case ShapeKind::cylinder:
      c.positive("size_m[0] (radius)", size_m[0]);
      c.positive("size_m[2] (height)", size_m[2]);
      break;
    case ShapeKind::mesh: break;
  }
  c.positive("scale", mesh_scale_to_m);
  c.require(hull_max_vertices >= 4, "hull_max_vertices", hull_max_vertices, "must be >= 4");
  for (int i = 0; i < 3; ++i) {
    c.require(std::isfinite(com_offset_m[i]), "com_offset_m[" + std::to_string(i) + "]",
              com_offset_m[i], "must be finite");
    c.require(std::abs(com_offset_fraction[i]) <= 0.5, std::string("com_offset_") + "xyz"[i] + "_fraction",
              com_offset_fraction[i], "must be in [-0.5, 0.5]");
  }
  return std::move(c).problems();
}

}  // namespace griplab::engine
