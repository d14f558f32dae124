#pragma once
// Where a trial's pre-grasp comes from (grasp.source) and how a prediction looks and searches
// (camera.*, grasp.*).

#include "engine/grasp/camera_view.h"
#include "engine/grasp/grasp_search_settings.h"

namespace griplab::engine {

/// Where a trial's pre-grasp comes from.
enum class GraspSource {
  bounding_box,  ///< the automatic grasp from the object's world bounds (hand_scene.h, pinch_scene.h)
  card,          ///< the palm pose given in the experiment (scene.palm_pose; articulated hands)
  prediction,    ///< from the camera's point cloud (hand_pregrasp.h, pinch_pregrasp.h)
  oracle,        ///< the same from the object's full surface and true centre of mass
};

struct GraspPredictionSettings {
  CameraView camera;
  GraspSearchSettings search;
  bool keep_frame = false;  ///< keep the camera's frame in the result (pictures; 13 MB)
};

}  // namespace griplab::engine
