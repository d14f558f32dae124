#include "engine/world_settings.h"

#include "engine/field_check.h"

namespace griplab::engine {

std::vector<std::string> WorldSettings::validate() const {
  FieldCheck c("world");
  c.require(time_step_s > 0.0 && time_step_s <= 0.01, "time_step_s", time_step_s,
            "must be in (0, 0.01]");
  c.require(gravity_z_m_s2 < 0.0, "gravity_z_m_s2", gravity_z_m_s2, "must be < 0 (z is up)");
  c.require(solver_iterations >= 1, "solver_iterations", solver_iterations, "must be >= 1");
  c.require(split_impulse_erp > 0.0 && split_impulse_erp <= 1.0, "split_impulse_erp",
            split_impulse_erp, "must be in (0, 1]");
  c.require(contact_margin_m > 0.0 && contact_margin_m < 0.01, "contact_margin_m",
            contact_margin_m, "must be in (0, 0.01)");
  c.positive("contact_breaking_threshold_m", contact_breaking_threshold_m);
  c.non_negative("linear_sleep_threshold_m_s", linear_sleep_threshold_m_s);
  c.positive("max_speed_m_s", max_speed_m_s);
  c.positive("sliding_speed_m_s", sliding_speed_m_s);
  return std::move(c).problems();
}

}  // namespace griplab::engine
