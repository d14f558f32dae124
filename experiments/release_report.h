#pragma once
// How the hand let go, over a run's trials (issue "tactile synergy": the acceptance figures of
// syn_pick_place and syn_handover), appended to summary.md after a run whose trials carry the
// place or handover measures (release_watch.h). Counts are over the trials that were
// simulated (not invalid, not no_grasp), each proportion with its Wilson 95 % interval.
//
//   ## Place and release     per run: trials; false releases (RELEASE before the support
//                            contact); released within 0.3 s of the support contact; carried
//                            without a drop (not slipped: held or damaged before the place);
//                            fingers free at the end; the release delay's median and largest;
//                            slip during transport and peak fingertip force, mean and largest
//   ## Handover              the pulls in four regions of direction and size, and the share
//                            of each that RELEASE answered:
//                              within 90 deg of gravity (no release wanted),
//                              more than 90 deg from gravity and larger than the weight,
//                              of these, the ones whose upward part exceeds the weight (the
//                              net force on the fingers then points up: what the controller
//                              can see), and the others

#include "experiments/result_store.h"

#include <string>

namespace griplab::experiments {

/// Largest delay from support contact to RELEASE that counts as prompt [s].
inline constexpr double kPromptRelease_s = 0.3;

/// The markdown sections for the measures `store` holds; empty when it holds neither group.
[[nodiscard]] std::string release_report_markdown(const ResultStore& store);

}  // namespace griplab::experiments
