#include "engine/grasp/grasp_search_settings.h"

#include "engine/field_check.h"

#include <cmath>

namespace griplab::engine {

std::vector<std::string> GraspSearchSettings::validate() const {
  FieldCheck c("grasp");
  c.require(margin_m >= 0.0 && margin_m <= 0.05, "margin_m", margin_m, "must be in [0, 0.05] m");
  c.require(directions >= 2 && directions <= 360, "directions", directions, "must be in [2, 360]");
  c.require(!tilts_rad.empty() && tilts_rad.size() <= 16, "tilts_rad", static_cast<double>(tilts_rad.size()),
            "needs 1 to 16 angles");
  for (const double t : tilts_rad) c.require(std::abs(t) <= 1.2, "tilts_rad", t, "each must be within +-1.2 rad");
  c.require(!lifts_m.empty() && lifts_m.size() <= 16, "lifts_m", static_cast<double>(lifts_m.size()),
            "needs 1 to 16 heights");
  for (const double l : lifts_m) c.require(std::abs(l) <= 0.2, "lifts_m", l, "each must be within +-0.2 m");
  c.require(com_weight >= 0.0 && com_weight <= 100.0, "com_weight", com_weight, "must be in [0, 100]");
  c.require(tilt_weight >= 0.0 && tilt_weight <= 100.0, "tilt_weight", tilt_weight, "must be in [0, 100]");
  return std::move(c).problems();
}

}  // namespace griplab::engine
