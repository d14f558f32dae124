#pragma once
// The prediction stage for an articulated hand (TacDexGrasp Algorithm 1, before the squeeze):
// the scene as a camera sees it before the hand comes in, the object's segmented single-view
// point cloud, a pre-grasp palm pose chosen from it (palm_grasp.h) and collision-checked
// against the table and the object with FCL (pregrasp_clearance.h). The open posture and the
// squeeze direction stay the hand card's (pre_grasp_posture_rad, delta_q_grasp_rad).
//
// The camera (camera_view.h) sees the scene without the hand (it waits outside the view); other
// objects are in it and may hide the target.
//
// The oracle: the same choice with full knowledge, the object's whole collision surface as
// its points (no completion) and its true centre of mass.

#include "engine/camera/depth_frame.h"
#include "engine/grasp/grasp_source.h"
#include "engine/grasp/palm_grasp.h"
#include "engine/hand_scene.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace griplab::engine {

struct HandPregrasp {
  std::optional<Eigen::Isometry3d> T_W_B;  ///< the chosen palm pose; empty: no grasp
  std::string no_grasp_reason;
  std::size_t visible_points = 0;  ///< object points the estimate used
  int candidates = 0;
  int checked = 0;
  PalmCandidate chosen;
  VisibleObject object;            ///< the estimate the choice came from
  std::optional<DepthFrame> frame;  ///< the camera's (noisy) frame, with keep_frame
  PinholeCamera camera;             ///< the camera that took it
  int object_ray_body = -1;         ///< the object's id in frame.body
};

/// Predicts `spec`'s pre-grasp (its palm_pose and palm_T_W_B are ignored). `seed` draws the
/// depth noise. Throws InputError when the scene cannot be built or the hand has no finger
/// named "thumb"; everything the camera and the geometry can fail at is a no-grasp reason.
[[nodiscard]] HandPregrasp predict_hand_pregrasp(const HandSceneSpec& spec, const GraspPredictionSettings& settings,
                                                 bool oracle, std::uint64_t seed);

}  // namespace griplab::engine
