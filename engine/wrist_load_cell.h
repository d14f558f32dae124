#pragma once
// The 6-axis wrist load cell between the arm and the hand (SPEC §3).
//
// Sensor frame S: the hand frame (hand_spec.h) moved up to the wrist, so on a level hand z_S
// is up. `f_S` is the force the HAND exerts ON THE ARM, expressed in S; `tau_S` the torque
// about the sensor origin. The cell is tared at the start of a trial (hand in the air, open),
// so the tared reading is the load the hand has picked up: holding an object of mass m on a
// level hand at rest reads f_S.z = -m g. `load_N` = -f_S.z is the LGC paper's wrist load.

#include "engine/random.h"
#include "engine/sensor_spec.h"
#include "engine/wrench.h"

#include <Eigen/Core>

namespace griplab::engine {

struct WristReading {
  Wrench wrench;
  [[nodiscard]] double load_N() const { return -wrench.f_S.z(); }
};

/// Tared reading: (ideal - tare), then noise, the signed range (sensor_spec.h) and resolution
/// per component: `force_spec` for the three force channels, `torque_spec` for the torques.
[[nodiscard]] WristReading measure_wrist(const Wrench& ideal, const Wrench& tare,
                                         const SensorSpec& force_spec,
                                         const SensorSpec& torque_spec, Rng& rng);

}  // namespace griplab::engine
