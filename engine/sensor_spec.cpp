#include "engine/sensor_spec.h"

#include "engine/field_check.h"

namespace griplab::engine {

std::vector<std::string> SensorSpec::validate(const std::string& prefix) const {
  FieldCheck c(prefix);
  c.require(rate_Hz > 0.0 && rate_Hz <= 1e5, "rate_Hz", rate_Hz, "must be in (0, 1e5]");
  c.require(range_max > range_min, "range_max", range_max, "must be > range_min");
  c.non_negative("resolution", resolution);
  c.non_negative("noise_std", noise_std);
  return std::move(c).problems();
}

}  // namespace griplab::engine
