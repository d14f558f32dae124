#pragma once
// The hand's sensors at their own rates, sample and hold (SPEC §3), into the policy's
// Observation:
//   tactile sensors  every 1/sensors.tactile.rate_Hz, from the ideal totals of the last step
//   wrist F/T        every 1/sensors.wrist.rate_Hz, tared at every sample while `taring`
// One seeded generator draws every channel's noise, tactile sensors first (in the hand's
// order), then the wrist, so a trial's readings depend on its seed alone.

#include "engine/random.h"
#include "engine/scene.h"
#include "engine/sensor_spec.h"
#include "engine/tactile_pad.h"
#include "engine/wrist_load_cell.h"
#include "experiments/trial_protocol.h"
#include "policies/observation.h"

#include <cstdint>
#include <span>
#include <vector>

namespace griplab::experiments {

struct SensorSuite {
  engine::SensorSpec wrist_force{.rate_Hz = 100.0};
  engine::SensorSpec wrist_torque{.rate_Hz = 100.0};
  engine::SensorSpec tactile{.rate_Hz = 50.0, .range_min = 0.0, .range_max = 1e9};

  [[nodiscard]] std::vector<std::string> validate() const;
};

/// Throws InputError listing every bad field of `protocol` (at the world's step `dt_s`) and
/// of `sensors`.
void require_valid(const TrialProtocol& protocol, const SensorSuite& sensors, double dt_s);

/// Steps per sample of a channel at `rate_Hz`, at least one.
[[nodiscard]] long steps_per_sample(double rate_Hz, double dt_s);

class SensorSampler final {
 public:
  SensorSampler(const SensorSuite& sensors, double dt_s, int tactile_sensors, std::uint64_t seed);

  /// Takes the samples due at step `k`: the tactile sensors from `ideal` (the totals after the
  /// last step, one per sensor), the wrist from `scene`.
  void sample(long k, const engine::Scene& scene, std::span<const engine::PadTotals> ideal,
              bool taring);

  /// The held readings as a policy sees them, stamped `t_s`.
  [[nodiscard]] const policies::Observation& observation(double t_s);
  [[nodiscard]] const engine::PadTotals& tactile(int sensor) const {
    return tactile_[static_cast<std::size_t>(sensor)];
  }
  [[nodiscard]] const engine::WristReading& wrist() const { return wrist_; }

 private:
  SensorSuite sensors_;
  long tactile_every_;
  long wrist_every_;
  engine::Rng rng_;
  std::vector<engine::PadTotals> tactile_;
  std::vector<Eigen::Isometry3d> T_W_T_;  ///< sensor poses at their last sample
  engine::Wrench tare_;
  engine::WristReading wrist_;
  policies::Observation observation_;
};

}  // namespace griplab::experiments
