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
  c.positive("trace_rate_Hz", trace_rate_Hz);
  return std::move(c).problems();
}

}  // namespace griplab::experiments
