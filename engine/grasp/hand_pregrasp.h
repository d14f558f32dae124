#pragma once
// The prediction stage for an articulated hand (TacDexGrasp Algorithm 1, before the squeeze):
// the scene as a camera sees it before the hand comes in, the object's segmented single-view
// point cloud, a pre-grasp palm pose chosen from it (palm_grasp.h) and collision-checked
// against the table and the object with FCL (pregrasp_clearance.h). The open posture and the
// squeeze direction stay the hand card's (pre_grasp_posture_rad, delta_q_grasp_rad).
//
// The camera: an Azure Kinect NFOV depth camera (camera/pinhole_camera.h) with its noise model
// (camera/depth_noise.h), at `distance_m` from its aim point on the table, `elevation_rad` above
// the horizontal, `azimuth_rad` about world z from +x. The hand is left out of the image (it
// waits outside the view); other objects are in it and may hide the target.
//
// The oracle: the same choice with full knowledge, the object's whole collision surface as
// its points (no completion) and its true centre of mass.

#include "engine/camera/depth_frame.h"
#include "engine/grasp/palm_grasp.h"
#include "engine/hand_scene.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace griplab::engine {

/// Where an articulated hand's pre-grasp comes from.
enum class GraspSource {
  bounding_box,  ///< the automatic top grasp from the object's world bounds (hand_scene.h)
  card,          ///< the palm pose given in the experiment (scene.palm_pose)
  prediction,    ///< from the camera's point cloud (this file)
  oracle,        ///< from the object's full surface and true centre of mass (this file)
};

/// Pixels lost at a silhouette: the depth-edge pixel, the grazing band and a pixel of
/// quantization (a 96 mm ball seen at 0.8 m from 50 degrees up looks 9 mm narrower).
inline constexpr double kEdgeAllowance_px = 2.5;

struct CameraView {
  double distance_m = 0.8;
  double elevation_rad = 0.87;  ///< 50 degrees
  double azimuth_rad = 0.0;
  Eigen::Vector2d aim_W = Eigen::Vector2d::Zero();  ///< aim point on the table, world xy [m]
  bool noise = true;

  /// The camera's position, world frame [m].
  [[nodiscard]] Eigen::Vector3d eye_W() const;
  /// How far beyond the visible points an object's silhouette may lie: kEdgeAllowance_px
  /// pixels at the aim distance (visible_object.h) [m].
  [[nodiscard]] double edge_allowance_m() const;

  /// Every bad field, named "camera.<key> = <value>: ...".
  [[nodiscard]] std::vector<std::string> validate() const;
};

struct HandPredictionSettings {
  CameraView camera;
  PalmGraspSettings palm;
  bool keep_frame = false;  ///< keep the camera's frame in the result (pictures; 13 MB)
};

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
[[nodiscard]] HandPregrasp predict_hand_pregrasp(const HandSceneSpec& spec, const HandPredictionSettings& settings,
                                                 bool oracle, std::uint64_t seed);

}  // namespace griplab::engine
