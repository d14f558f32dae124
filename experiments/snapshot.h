#pragma once
// Pictures of a trial (`griplab snapshot EXPERIMENT --trial I --at T1,T2,...`): the trial runs
// again (its row is the one trials.csv has) and, at the first trace sample at or after each
// requested time, a depth camera over the simulated scene (engine/camera/world_mirror.h) renders
// it with diffuse shading to OUT/trial-<I>-t<T>.png: the table light grey, the grasped object
// orange, other objects blue, the hand dark grey, lit from above and behind the camera. The
// bodies are the scene's own surfaces (Scene::body_surfaces): an articulated hand's links, or
// the pinch gripper's pads and palm.
//
// The camera looks at a point 40 mm above the object's starting centre of mass from 0.34 m in
// front (-y), 0.26 m to the side (+x) and 0.22 m above, 800 x 600 pixels over a 50 degree
// horizontal field of view. Times
// are simulated seconds from the trial's start, resolved to the protocol's trace rate
// (protocol.trace_rate_Hz, 200 Hz by default).
//
// With `forces`, each fingertip's force on the object is drawn as a red bar from its centre of
// pressure, 20 mm per newton (the force on the object: the sensor's normal along its z, its
// shear reversed), as the fingertip sensors measure it.
//
// Stage snapshots (`[report] snapshot_trials` of a run): the same pictures at the pre-grasp
// (the first sample), at the start of the lift, at the start of the hold and at the end (an
// articulated hand's "done" sample; the pinch gripper's trial ends in its hold), named
// trial-<I>-<stage>.png, and for a trial whose grasp comes from the camera (grasp.source =
// prediction) what that camera saw, trial-<I>-camera.png: depth in grey (near dark, far
// light), the segmented object orange, pixels without a return black.

#include "experiments/experiment.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace griplab::experiments {

struct SnapshotResult {
  TrialRow row;
  std::vector<std::filesystem::path> images;  ///< one per requested time reached, in order
  std::vector<double> taken_at_s;             ///< the sample time of each image (NaN: the camera's)
};

struct SnapshotOptions {
  bool forces = false;  ///< fingertip force bars
};

/// Length of a force bar per newton [m].
inline constexpr double kForceBar_m_per_N = 0.02;

/// Throws InputError for a trial out of range, or times that are not finite, negative or not
/// increasing.
[[nodiscard]] SnapshotResult write_snapshots(const Experiment& experiment, std::uint64_t trial,
                                             const std::vector<double>& at_s, const std::filesystem::path& dir,
                                             const SnapshotOptions& options = {});

/// The stage snapshots (header). Throws InputError as write_snapshots does. A trial without a
/// grasp (no_grasp) has only its camera picture.
[[nodiscard]] SnapshotResult write_stage_snapshots(const Experiment& experiment, std::uint64_t trial,
                                                   const std::filesystem::path& dir,
                                                   const SnapshotOptions& options = {});

}  // namespace griplab::experiments
