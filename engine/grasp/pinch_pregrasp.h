#pragma once
// The prediction stage for the parallel jaw: the trial's scene as the camera (camera_view.h)
// sees it without the gripper (the table and the object), the object's segmented cloud with
// normals estimated from it (camera/cloud_normals.h), and the pre-grasp chosen from them
// (pinch_grasp.h). The oracle makes the same choice from the object's whole collision surface
// (the vertices of its convex hull, each with the mean normal of its faces) and its true centre
// of mass.

#include "engine/camera/depth_frame.h"
#include "engine/grasp/grasp_source.h"
#include "engine/grasp/pinch_grasp.h"
#include "engine/pinch_scene.h"

#include <cstdint>
#include <optional>
#include <string>

namespace griplab::engine {

struct PinchPregraspResult {
  std::optional<PinchPregrasp> pregrasp;  ///< empty: no grasp
  std::string no_grasp_reason;
  std::size_t visible_points = 0;
  int candidates = 0;
  int checked = 0;
  PinchCandidate chosen;
  VisibleObject object;
  std::optional<DepthFrame> frame;  ///< the camera's (noisy) frame, with keep_frame
  PinholeCamera camera;             ///< the camera that took it
  int object_ray_body = -1;         ///< the object's id in frame.body
};

/// Predicts `spec`'s pre-grasp (its own pregrasp is ignored); `seed` draws the depth noise.
/// Throws InputError when the scene cannot be built; everything the camera and the geometry
/// can fail at is a no-grasp reason.
[[nodiscard]] PinchPregraspResult predict_pinch_pregrasp(const SceneSpec& spec, const GraspPredictionSettings& settings,
                                                         bool oracle, std::uint64_t seed);

}  // namespace griplab::engine
