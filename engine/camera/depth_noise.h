#pragma once
// A depth camera's measurement errors, applied to an ideal DepthFrame with a seeded generator:
//
//   range noise    depth + N(0, sigma(z)^2), sigma(z) = sigma_0_m + sigma_quadratic_per_m * z^2
//                  (time-of-flight and structured-light errors grow with range)
//   grazing angle  a pixel whose surface faces the ray at |cos| < grazing_min_cos returns nothing
//   depth edges    a pixel whose 4-neighbour depth differs by more than edge_jump_m (or that
//                  borders a pixel without a return) returns nothing: mixed pixels at
//                  silhouettes
//
// Dropped pixels get NaN depth. The defaults are griplab's choices, inside the Azure Kinect's
// specified random error (standard deviation <= 17 mm, Azure Kinect DK hardware
// specification): 1.6 mm at 0.5 m, 5 mm at 2 m, 16 mm at 3.86 m; dropout beyond 80 degrees of
// incidence and at 20 mm depth steps.

#include "engine/camera/depth_frame.h"

#include <cstdint>

namespace griplab::engine {

struct DepthNoise {
  double sigma_0_m = 0.0012;
  double sigma_quadratic_per_m = 0.001;
  double grazing_min_cos = 0.17364817766693033;  ///< cos(80 deg)
  double edge_jump_m = 0.02;

  [[nodiscard]] double sigma_m(double depth_m) const { return sigma_0_m + sigma_quadratic_per_m * depth_m * depth_m; }
};

/// `ideal` as the camera measures it (header); the same seed gives the same frame.
[[nodiscard]] DepthFrame with_noise(const DepthFrame& ideal, const PinholeCamera& camera, const DepthNoise& noise,
                                    std::uint64_t seed);

}  // namespace griplab::engine
