#pragma once
// Outcome of one grasp trial and its continuous metrics (SPEC §3, "Outcomes").
//
// The label is the first that applies, in this order:
//   invalid  - the simulation failed (NaN, explosion, tunnelling); `invalid_reason` says how,
//   no_grasp - the grasp stage found no pre-grasp (nothing seen, every candidate colliding),
//              so nothing was simulated; `invalid_reason` says why,
//   damaged  - a fragile object's damage criterion was exceeded,
//   slipped  - the object left the grasp, or slid more than the card's tolerance after the lift,
//   held     - none of the above.
// `slipped` and `damaged` are also reported as independent booleans.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace griplab::engine {

enum class Outcome { held, slipped, damaged, invalid, no_grasp };

[[nodiscard]] std::string_view to_string(Outcome outcome);
/// Parses "held", "slipped", "damaged", "invalid" or "no_grasp"; nullopt for anything else.
[[nodiscard]] std::optional<Outcome> outcome_from_string(std::string_view text);

struct TrialMetrics {
  bool slipped = false;
  bool damaged = false;
  /// Largest grip (mean of the two pads' normal forces) during the trial, each pad's force
  /// averaged over the object's damage window.
  double peak_grip_N = 0.0;
  double final_grip_N = 0.0;    ///< grip at the end of the trial (instantaneous)
  /// Largest single-pad normal force, averaged over the damage window (the damage input).
  double peak_contact_N = 0.0;
  double slip_mm = 0.0;         ///< largest object displacement relative to the hand after the lift
  double lift_mm = 0.0;         ///< object height gain at the end of the trial
  double sim_s = 0.0;           ///< simulated time
  std::string invalid_reason;   ///< empty unless the simulation failed or found no grasp
  bool no_grasp = false;        ///< the grasp stage found no pre-grasp (invalid_reason: why)
  /// The protocol's own measures, in the order of its experiment's measure keys (a hand
  /// trial's hold checks, hand_trial.h); empty for protocols without any. NaN = not measured.
  std::vector<double> measures;
};

/// The single label of SPEC §3 from the metrics (invalid, or no_grasp, if `invalid_reason` is
/// not empty).
[[nodiscard]] Outcome classify(const TrialMetrics& metrics);

}  // namespace griplab::engine
