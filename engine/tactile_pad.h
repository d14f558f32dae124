#pragma once
// The tactile pad sensor (SPEC §3): per-contact normal force and shear in the pad frame
// (contact_record.h, as the engine reports them) and per-pad totals.
//
// A reading is a pure function of the ideal contacts plus a separate, seeded noise step, so
// ideal and noisy readings can both be logged. The noise model (sensor_spec.h) applies to the
// totals: each component gets independent Gaussian noise; a normal force below `range_min`
// reads 0 (a Flexiforce pad's 0.1 N floor), one above `range_max` saturates; then the value
// is quantized to `resolution`. Shear channels saturate at +-range_max.

#include "engine/contact_record.h"
#include "engine/random.h"
#include "engine/sensor_spec.h"

#include <Eigen/Core>

#include <span>

namespace griplab::engine {

struct PadTotals {
  double normal_N = 0.0;                              ///< total normal force, >= 0 pressed
  Eigen::Vector2d shear_P = Eigen::Vector2d::Zero();  ///< total shear on the pad, P x and y
  Eigen::Vector3d cop_P = Eigen::Vector3d::Zero();    ///< centre of pressure; zero if unloaded
  /// The contacts' normal (from the object into the pad), weighted by their normal forces and
  /// normalized; -z_P if unloaded. Reported as is: a geometric reading, without noise.
  Eigen::Vector3d n_P = -Eigen::Vector3d::UnitZ();
};

/// Ideal totals of a pad's contacts.
[[nodiscard]] PadTotals pad_totals(std::span<const TactileContact> contacts);

/// The totals as the sensor reports them: `spec`'s noise, range and resolution applied.
[[nodiscard]] PadTotals measure_pad(const PadTotals& ideal, const SensorSpec& spec, Rng& rng);

/// Noise, then saturation to [lo, hi], then quantization, for one channel.
[[nodiscard]] double apply_channel_model(double ideal, double lo, double hi,
                                         const SensorSpec& spec, Rng& rng);

/// Noise, then the signed range of `spec` (sensor_spec.h), then quantization.
[[nodiscard]] double apply_signed_channel_model(double ideal, const SensorSpec& spec, Rng& rng);

}  // namespace griplab::engine
