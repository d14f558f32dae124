#pragma once
// A league of policies on the same objects and draws (`[report] table = "league"`, with
// experiment.paired_axes naming the policy axis so every policy sees the same masses, friction
// coefficients and centre-of-mass offsets): league.md beside summary.md, and plots/league.*.
//
// league.md:
//   ## League          one row per policy (its trials' `policy` column, in order of first
//                      appearance): its trials, those invalid or without a grasp (failures,
//                      as in summary.md); success (held), slip (slipped, slid at most
//                      kDropSlip_m: still carried), drop (slipped further: the object left the
//                      grasp) and damage over all its trials, each with its Wilson 95 %
//                      interval; the hold normal force (final_grip_N: the mean over the hand's
//                      tactile sensors at the end) and the peak single-contact normal force
//                      (peak_contact_N), means over the trials that were simulated; the median
//                      grasp time (grasp_time_s: from the start of the close to the grasp made)
//   ## Success by object family / ## Damage by object family
//                      one column block per family of [report] families (objects in none:
//                      "other"): k / n and the rate
//   ## Pairwise        every pair of policies: the difference of their success rates with
//                      Newcombe's hybrid score 95 % interval (statistics.h); the draws are
//                      paired, the interval is the unpaired one, so it is conservative
// plots/league.{dat,gp,svg,png}: success rate per policy and family, a grouped bar chart.

#include "experiments/experiment_file.h"
#include "experiments/result_store.h"

#include <filesystem>
#include <string>
#include <vector>

namespace griplab::experiments {

/// The slide past which a slipped trial counts as a drop [m] (experiments/hand_trial.h's
/// kHandLiftSlipLimit_m: the object left the grasp).
inline constexpr double kDropSlip_m = 0.02;

/// league.md's text for the rows of `store`.
[[nodiscard]] std::string league_markdown(const ResultStore& store, const std::vector<ObjectFamily>& families);

struct LeagueFiles {
  std::filesystem::path markdown;  ///< league.md
  std::string text;                ///< its text
  std::filesystem::path figure;    ///< plots/league.svg, empty if gnuplot could not draw it
  std::string note;                ///< why there is no figure, if there is none
};

/// Writes league.md into `out_dir` and the figure into out_dir/plots with `gnuplot`, from one
/// pass over the store.
LeagueFiles write_league(const ResultStore& store, const std::vector<ObjectFamily>& families,
                         const std::filesystem::path& out_dir, const std::filesystem::path& gnuplot);

}  // namespace griplab::experiments
