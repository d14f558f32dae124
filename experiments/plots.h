#pragma once
// Figures of a sweep, drawn by gnuplot into the run's plots/ directory (SPEC §6).
//
// Each figure NAME is three files side by side: NAME.dat (the numbers), NAME.gp (the gnuplot
// script, which reads NAME.dat from its own directory) and the rendered NAME.svg and NAME.png
// (pngcairo when gnuplot has it, else png). `cd plots && gnuplot NAME.gp` redraws a figure.
//
// Figures
//   success_vs_KEY  success rate (held / trials) against each numeric swept parameter KEY that
//                   takes at least two values, with 95 % Wilson interval bars; one line per
//                   combination of object, policy and the other swept parameters
//   outcomes        one stacked bar per group: held, slipped, damaged, invalid trials
//
// Without gnuplot the scripts and data are still written and PlotResult::note says so (once).
// The overlaid force traces of chosen trials (plots/traces.*) are trace_overlay.h's.

#include "experiments/gnuplot_figure.h"
#include "experiments/report_writers.h"
#include "experiments/run_context.h"

#include <filesystem>
#include <string>
#include <vector>

namespace griplab::experiments {

struct PlotOptions {
  std::filesystem::path gnuplot = find_gnuplot();  ///< empty or missing: write scripts only
};

struct PlotResult {
  std::vector<std::filesystem::path> scripts;  ///< the .gp files written
  std::vector<std::filesystem::path> figures;  ///< the .svg/.png files rendered
  std::string note;  ///< one line for the user when something was not rendered, else empty
};

/// Writes every figure of `summary` into `plots_dir` (created if needed). A gnuplot failure
/// is reported in the note (its output is kept in NAME.log), never thrown; failing to write
/// the scripts or data throws std::runtime_error naming the file.
PlotResult write_plots(const SweepSummary& summary, const RunContext& context,
                       const std::filesystem::path& plots_dir, const PlotOptions& options = {});

}  // namespace griplab::experiments
