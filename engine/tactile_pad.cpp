#include "engine/tactile_pad.h"

#include <algorithm>
#include <cmath>

namespace griplab::engine {

PadTotals pad_totals(std::span<const TactileContact> contacts) {
  PadTotals t;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d normals = Eigen::Vector3d::Zero();
  for (const TactileContact& c : contacts) {
    t.normal_N += c.normal_N();
    t.shear_P += c.shear_P();
    moment += c.normal_N() * c.p_P;
    normals += std::max(c.normal_N(), 0.0) * c.n_P;
  }
  if (t.normal_N > 0.0) t.cop_P = moment / t.normal_N;
  if (normals.norm() > 0.0) t.n_P = normals.normalized();
  return t;
}

double apply_channel_model(double ideal, double lo, double hi, const SensorSpec& spec,
                           Rng& rng) {
  double v = ideal;
  if (spec.noise_std > 0.0) v += rng.normal(0.0, spec.noise_std);
  v = std::clamp(v, lo, hi);
  if (spec.resolution > 0.0) v = spec.resolution * std::round(v / spec.resolution);
  return v;
}

double apply_signed_channel_model(double ideal, const SensorSpec& spec, Rng& rng) {
  if (spec.range_min < 0.0) return apply_channel_model(ideal, spec.range_min, spec.range_max, spec, rng);
  double v = apply_channel_model(ideal, -spec.range_max, spec.range_max, spec, rng);
  if (std::abs(v) < spec.range_min) v = 0.0;
  return v;
}

PadTotals measure_pad(const PadTotals& ideal, const SensorSpec& spec, Rng& rng) {
  PadTotals r = ideal;
  r.normal_N = apply_channel_model(ideal.normal_N, -spec.range_max, spec.range_max, spec, rng);
  if (r.normal_N < spec.range_min) r.normal_N = 0.0;  // below the pad's floor: no reading
  for (int i = 0; i < 2; ++i) {
    // The shear channels saturate at the normal channel's range_max; they have no dead band.
    r.shear_P[i] = apply_channel_model(ideal.shear_P[i], -spec.range_max, spec.range_max, spec, rng);
  }
  return r;
}

}  // namespace griplab::engine
