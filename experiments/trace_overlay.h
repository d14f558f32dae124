#pragma once
// The force traces of chosen trials overlaid in one figure, as in the LGC paper's Fig. 2, 4
// and 5: after `griplab run` for the trials of `[report] trace_trials`, and for
// `griplab trace` with several --trial.
//
// Files, in the run directory OUT:
//   traces/trial-<i>.csv   trial i's time series (columns: kTraceColumns, trace_writer.h)
//   plots/traces.gp        the gnuplot script; it reads ../traces/trial-<i>.csv
//   plots/traces.svg/.png  two panels on one time axis [s]: above, the measured wrist load
//                          F_L [N]; below, the desired grip F_GP [N] (dashed) and the measured
//                          grip, the mean of the two pads' measured normal forces [N] (solid).
//                          One colour per trial; the legend names each trial by its group
//                          (trace_legend) and outcome.
//                          Articulated hands instead: one panel per trial, each fingertip's
//                          measured normal force (solid) and the hand policy's target for it
//                          (dashed), one colour per finger (TacDexGrasp's Fig. 3); at most
//                          12 trials, and all of one hand.
//
// The trials are simulated again (TrialSource::run is a pure function of the trial index), so
// their rows are those of trials.csv; nothing else in OUT is written.

#include "experiments/experiment.h"
#include "experiments/gnuplot_figure.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace griplab::experiments {

struct TraceOverlayOptions {
  unsigned jobs = 0;                                   ///< threads; 0 = one per hardware thread
  std::filesystem::path gnuplot = find_gnuplot();      ///< empty or missing: write the script only
};

struct TraceOverlayResult {
  std::vector<TrialRow> rows;               ///< the traced trials, in the order asked for
  std::vector<std::filesystem::path> csvs;  ///< OUT/traces/trial-<i>.csv, same order
  std::filesystem::path script;             ///< OUT/plots/traces.gp
  std::filesystem::path figure;             ///< OUT/plots/traces.svg, empty if not rendered
  std::string note;                         ///< one line for the user when it was not rendered
};

/// "trial 12: tomato load_grip_filter K_L=0.5 (slipped)": the trial index, the object if an
/// object key (object.card, object.mesh) is swept, the policy, every other swept key of
/// `swept_keys` without its section ("policy.K_L" -> "K_L") with its value, and the outcome.
[[nodiscard]] std::string trace_legend(const TrialRow& row,
                                       const std::vector<std::string>& swept_keys);

/// Simulates `trials` of `experiment` with tracing and writes the files above into `out_dir`.
/// Throws InputError if a trial index is out of range or given twice, or the directories
/// cannot be written; a gnuplot failure is only reported in the note.
[[nodiscard]] TraceOverlayResult write_trace_overlay(const Experiment& experiment,
                                                     const std::vector<std::uint64_t>& trials,
                                                     const std::filesystem::path& out_dir,
                                                     const TraceOverlayOptions& options = {});

}  // namespace griplab::experiments
