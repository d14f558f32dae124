#pragma once
// `griplab trace`: one trial's time series as CSV, with a gnuplot figure of force against
// time (wrist load, desired grip, measured pad normal forces), like the LGC paper's Fig. 2/4.
// Several trials overlaid in one figure are trace_overlay.h's.

#include "experiments/experiment.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace griplab::experiments {

/// The columns of a trace CSV, in order; forces in N, torques in N m, positions in m (world
/// frame), wrist readings tared and in the sensor frame, pad shear in the pad frame
/// (experiments/pinch_trial.h, TraceSample).
inline constexpr std::array<std::string_view, 24> kTraceColumns = {
    "t_s", "phase",
    "wrist_fx_N", "wrist_fy_N", "wrist_fz_N", "wrist_tx_Nm", "wrist_ty_Nm", "wrist_tz_Nm",
    "load_N", "desired_grip_N", "actuator_N",
    "pad0_normal_N", "pad0_shear_x_N", "pad0_shear_y_N",
    "pad1_normal_N", "pad1_shear_x_N", "pad1_shear_y_N",
    "pad0_ideal_normal_N", "pad1_ideal_normal_N",
    "object_x_m", "object_y_m", "object_z_m", "hand_z_m", "slip_mm"};

/// The 1-based position of column `name` in kTraceColumns, as gnuplot's `using` counts.
/// Throws std::logic_error for a name that is not a column (a programming error).
[[nodiscard]] int trace_column(std::string_view name);

/// The columns of an articulated hand's trace CSV: time, phase, the tared wrist wrench, per
/// finger (card order) the measured normal and shear in its sensor frame and the ideal
/// normal, each joint's position and servo torque, the hand policy's mu and load, the object's
/// position and the palm's height, the slip, and a grasp-size policy's size, band, normal
/// force and tangential load (policies/hand_policy.h GraspEstimate; NaN without one).
[[nodiscard]] std::vector<std::string> hand_trace_columns(const engine::HandModel& hand);

/// Throws InputError ("--trial I: the experiment has N trials ...") unless
/// trial < experiment.trial_count().
void check_trace_trial(const Experiment& experiment, std::uint64_t trial);

/// Runs trial `trial` of `experiment` (checked as above) and writes its time series, one row
/// per TraceSample with the columns of kTraceColumns, to `file`, atomically; its directory is
/// created. Returns the trial's row, the same as experiment.run(trial) gives (wall_s aside).
/// Throws InputError if the directory cannot be written.
[[nodiscard]] TrialRow write_trace_csv(const Experiment& experiment, std::uint64_t trial,
                                       const std::filesystem::path& file);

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
