#pragma once
// How widely a grasp prediction searches and how it scores (palm_grasp.h for an articulated
// hand, pinch_grasp.h for the parallel jaw; the keys grasp.*). The jaw uses margin_m, half of
// `directions` over a half turn (the jaw is symmetric), lifts_m (heights of its closing axis)
// and com_weight; tilts_rad and tilt_weight are the palm's.

#include <string>
#include <vector>

namespace griplab::engine {

struct GraspSearchSettings {
  double margin_m = 0.005;
  int directions = 24;
  std::vector<double> tilts_rad = {0.0, -0.35, 0.35};
  std::vector<double> lifts_m = {0.0, 0.01, -0.01, 0.02, 0.03};
  double com_weight = 0.5;
  double tilt_weight = 0.1;

  /// Every bad field, named "grasp.<key> = <value>: ..."; empty when usable.
  [[nodiscard]] std::vector<std::string> validate() const;
};

}  // namespace griplab::engine
