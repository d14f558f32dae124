#include "engine/trial_outcome.h"

namespace griplab::engine {

std::string_view to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::held: return "held";
    case Outcome::slipped: return "slipped";
    case Outcome::damaged: return "damaged";
    case Outcome::invalid: return "invalid";
    case Outcome::no_grasp: return "no_grasp";
  }
  return "invalid";
}

std::optional<Outcome> outcome_from_string(std::string_view text) {
  for (Outcome o : {Outcome::held, Outcome::slipped, Outcome::damaged, Outcome::invalid, Outcome::no_grasp}) {
    if (text == to_string(o)) return o;
  }
  return std::nullopt;
}

Outcome classify(const TrialMetrics& metrics) {
  if (!metrics.invalid_reason.empty()) return metrics.no_grasp ? Outcome::no_grasp : Outcome::invalid;
  if (metrics.damaged) return Outcome::damaged;
  if (metrics.slipped) return Outcome::slipped;
  return Outcome::held;
}

}  // namespace griplab::engine
