#pragma once
// Pictures of a trial (`griplab snapshot EXPERIMENT --trial I --at T1,T2,...`): the trial runs
// again (its row is the one trials.csv has) and, at the first trace sample at or after each
// requested time, a depth camera over the simulated scene (engine/camera/world_mirror.h) renders
// it with diffuse shading to OUT/trial-<I>-t<T>.png: the table light grey, the grasped object
// orange, other objects blue, the hand dark grey, lit from above and behind the camera.
//
// The camera looks at a point 40 mm above the object's starting centre of mass from 0.34 m in
// front (-y), 0.26 m to the side (+x) and 0.22 m above, 800 x 600 pixels over a 50 degree
// horizontal field of view. Times
// are simulated seconds from the trial's start, resolved to the protocol's trace rate
// (protocol.trace_rate_Hz, 200 Hz by default). Articulated hands only: the pinch gripper's
// scene has no mirror yet, and asking for it is an InputError.

#include "experiments/experiment.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace griplab::experiments {

struct SnapshotResult {
  TrialRow row;
  std::vector<std::filesystem::path> images;  ///< one per requested time reached, in order
  std::vector<double> taken_at_s;             ///< the sample time of each image
};

/// Throws InputError for a trial out of range, a pinch-gripper trial, or times that are not
/// finite, negative or not increasing.
[[nodiscard]] SnapshotResult write_snapshots(const Experiment& experiment, std::uint64_t trial,
                                             const std::vector<double>& at_s, const std::filesystem::path& dir);

}  // namespace griplab::experiments
