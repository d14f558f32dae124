#include "experiments/pour_profile.h"

#include "engine/random.h"

#include <algorithm>

namespace griplab::experiments {
namespace {
constexpr std::uint64_t kPourStream = 0x9047F10ULL;
}  // namespace

PourProfile::PourProfile(const TrialProtocol& protocol, std::uint64_t trial_seed)
    : protocol_(protocol), cumulative_(static_cast<std::size_t>(protocol.pour_segments) + 1, 0.0) {
  if (protocol_.pour_mass_kg <= 0.0) return;
  engine::Rng rng(engine::splitmix64(trial_seed ^ kPourStream));
  for (std::size_t i = 1; i < cumulative_.size(); ++i) {
    cumulative_[i] = cumulative_[i - 1] + 1.0 + protocol_.pour_rate_variation * rng.uniform(-1.0, 1.0);
  }
  for (double& f : cumulative_) f /= cumulative_.back();
}

double PourProfile::poured_kg(double t_in_hold_s) const {
  if (protocol_.pour_mass_kg <= 0.0) return 0.0;
  const double s = std::clamp((t_in_hold_s - protocol_.pour_start_s) / protocol_.pour_s, 0.0, 1.0);
  const double x = s * protocol_.pour_segments;
  const auto i = std::min(static_cast<std::size_t>(x), cumulative_.size() - 2);
  const double fraction =
      cumulative_[i] + (x - static_cast<double>(i)) * (cumulative_[i + 1] - cumulative_[i]);
  return protocol_.pour_mass_kg * fraction;
}

}  // namespace griplab::experiments
