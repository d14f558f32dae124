#include "engine/hand_spec.h"

#include "engine/field_check.h"

namespace griplab::engine {

std::vector<std::string> HandSpec::validate() const {
  FieldCheck c("hand");
  c.positive("palm_mass_kg", palm_mass_kg);
  c.positive("finger_mass_kg", finger_mass_kg);
  c.positive("finger_length_m", finger_length_m);
  c.positive("max_opening_m", max_opening_m);
  c.positive("pad_width_m", pad_width_m);
  c.positive("pad_height_m", pad_height_m);
  c.positive("pad_thickness_m", pad_thickness_m);
  c.require(taxels_y >= 1 && taxels_y <= 32, "taxels_y", taxels_y, "must be in [1, 32]");
  c.require(taxels_z >= 1 && taxels_z <= 32, "taxels_z", taxels_z, "must be in [1, 32]");
  c.require(pad_modulus_Pa == 0.0 || (pad_modulus_Pa >= 1e4 && pad_modulus_Pa <= 1e11),
            "pad_modulus_Pa", pad_modulus_Pa, "must be 0 (rigid pad) or in [1e4, 1e11]");
  c.non_negative("pad_stiffness_N_per_m", pad_stiffness_N_per_m);
  c.non_negative("pad_damping_N_s_per_m", pad_damping_N_s_per_m);
  c.non_negative("pad_shear_stiffness_N_per_m", pad_shear_stiffness_N_per_m);
  c.non_negative("pad_shear_damping_N_s_per_m", pad_shear_damping_N_s_per_m);
  c.positive("pad_mass_kg", pad_mass_kg);
  c.positive("closing_speed_m_s", closing_speed_m_s);
  c.positive("finger_motor_force_N", finger_motor_force_N);
  c.positive("max_grip_N", max_grip_N);
  return std::move(c).problems();
}

}  // namespace griplab::engine
