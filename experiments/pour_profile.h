#pragma once
// The mass poured into the object during the hold (LGC Fig. 5; trial_protocol.h): the pour
// lasts `pour_s` from `pour_start_s` into the hold, in `pour_segments` equal time slices whose
// rates are 1 + pour_rate_variation * U(-1, 1), drawn once per trial from its own stream of
// the trial's seed and normalized to `pour_mass_kg`. Within a slice the rate is constant, so
// the poured mass is piecewise linear in time.

#include "experiments/trial_protocol.h"

#include <cstdint>
#include <vector>

namespace griplab::experiments {

class PourProfile final {
 public:
  PourProfile(const TrialProtocol& protocol, std::uint64_t trial_seed);

  /// Mass poured by `t_in_hold_s` seconds into the hold [kg]; 0 without a pour.
  [[nodiscard]] double poured_kg(double t_in_hold_s) const;

 private:
  TrialProtocol protocol_;
  std::vector<double> cumulative_;  ///< fraction poured at the end of each slice; [0] = 0
};

}  // namespace griplab::experiments
