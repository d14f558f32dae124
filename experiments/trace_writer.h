#pragma once
// `griplab trace`: one trial's time series as CSV, with a gnuplot figure of force against
// time (wrist load, desired grip, measured pad normal forces), like the LGC paper's Fig. 2/4.

#include "experiments/experiment.h"

#include <filesystem>
#include <string>

namespace griplab::experiments {

struct TraceResult {
  TrialRow row;
  std::filesystem::path csv;     ///< dir/trace.csv
  std::filesystem::path figure;  ///< dir/trace.svg (if gnuplot rendered it)
  std::string note;              ///< set when the figure was not rendered
};

/// Runs trial `trial` of `experiment` and writes trace.csv, trace.gp, trace.svg, trace.png
/// into `dir` (created). Throws InputError if the directory cannot be written.
[[nodiscard]] TraceResult write_trace(const Experiment& experiment, std::uint64_t trial,
                                      const std::filesystem::path& dir);

}  // namespace griplab::experiments
