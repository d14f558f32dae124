#include "experiments/trial_protocol.h"

#include "engine/field_check.h"

namespace griplab::experiments {

std::vector<std::string> TrialProtocol::validate() const {
  engine::FieldCheck c("protocol");
  c.non_negative("settle_s", settle_s);
  c.positive("close_timeout_s", close_timeout_s);
  c.positive("contact_threshold_N", contact_threshold_N);
  c.non_negative("squeeze_s", squeeze_s);
  c.non_negative("lift_height_m", lift_height_m);
  c.positive("lift_s", lift_s);
  c.non_negative("hold_s", hold_s);
  c.non_negative("pour_mass_kg", pour_mass_kg);
  c.non_negative("pour_start_s", pour_start_s);
  c.positive("pour_s", pour_s);
  c.require(pour_rate_variation >= 0.0 && pour_rate_variation < 1.0, "pour_rate_variation",
            pour_rate_variation, "must be in [0, 1)");
  c.require(pour_segments >= 1 && pour_segments <= 1000, "pour_segments", pour_segments,
            "must be in [1, 1000]");
  c.positive("trace_rate_Hz", trace_rate_Hz);
  return std::move(c).problems();
}

}  // namespace griplab::experiments
