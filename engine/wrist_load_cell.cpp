#include "engine/wrist_load_cell.h"

#include "engine/tactile_pad.h"

namespace griplab::engine {

WristReading measure_wrist(const Wrench& ideal, const Wrench& tare, const SensorSpec& force_spec,
                           const SensorSpec& torque_spec, Rng& rng) {
  WristReading r;
  for (int i = 0; i < 3; ++i) {
    r.wrench.f_S[i] = apply_signed_channel_model(ideal.f_S[i] - tare.f_S[i], force_spec, rng);
    r.wrench.tau_S[i] = apply_signed_channel_model(ideal.tau_S[i] - tare.tau_S[i], torque_spec, rng);
  }
  return r;
}

}  // namespace griplab::engine
