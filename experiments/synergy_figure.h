#pragma once
// The tactile synergy paper's figure (../shared/papers/tactile_synergy_grasp_release.txt, the
// figure of its experiment) for traced trials of policy tactile_synergy, one panel per trial
// on one time axis: the mean normal force f_n (blue), the band's low and high thresholds
// f_n^low and f_n^high (dashed purple and yellow), the tangential load f_t (green) [N], and
// the grasp size (red, right axis) [mm]; the four stages marked by vertical lines where they
// begin: 1 the grasp on the table (close and squeeze), 2 the lift, 3 the transport and hold,
// 4 the release (place and release phases). experiments/trace_overlay.h draws it in place of
// the per-finger panels when every traced trial ran tactile_synergy.

#include <filesystem>
#include <string>
#include <vector>

namespace griplab::experiments {

/// Where each of the four stages begins in a hand trace CSV (trace_writer.h), NaN for a stage
/// the trial never reached [s].
[[nodiscard]] std::vector<double> synergy_stage_starts_s(const std::filesystem::path& csv);

/// The gnuplot multiplot of the figure: `files` as the script reads them (relative to its
/// folder), `csvs` the same files from here (for the stage lines), one legend each.
[[nodiscard]] std::string synergy_overlay_plot(const std::string& title, const std::vector<std::string>& files,
                                               const std::vector<std::filesystem::path>& csvs,
                                               const std::vector<std::string>& legends,
                                               const std::vector<std::string>& columns);

}  // namespace griplab::experiments
