#pragma once
// The measurement model of one sensor channel (SPEC §3): sample rate, range, resolution and
// Gaussian noise. A reading is ideal value -> + noise -> range -> quantize.
//
// The range of a signed channel (wrist force and torque, pad shear) is read two ways:
//   range_min < 0:  the channel's span, values clamped to [range_min, range_max];
//   range_min >= 0: magnitudes, as a load cell's data sheet gives them: |value| below
//                   range_min reads 0, above range_max saturates, the sign is kept.
// The pad's normal force is unsigned: below range_min reads 0, above range_max saturates.

#include <string>
#include <vector>

namespace griplab::engine {

struct SensorSpec {
  double rate_Hz = 100.0;
  double range_min = -1e9;    ///< smallest reportable value (channel units)
  double range_max = 1e9;     ///< largest reportable value (channel units)
  double resolution = 0.0;    ///< quantization step; 0 = continuous
  double noise_std = 0.0;     ///< standard deviation of additive Gaussian noise

  /// Every bad field, prefixed with `prefix` (e.g. "sensors.wrist"); empty when valid.
  [[nodiscard]] std::vector<std::string> validate(const std::string& prefix) const;
  /// Sample period [s].
  [[nodiscard]] double period_s() const { return 1.0 / rate_Hz; }
};

}  // namespace griplab::engine
