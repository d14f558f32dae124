#include "engine/grasp/hand_pregrasp.h"

#include "engine/camera/depth_frame.h"
#include "engine/camera/depth_noise.h"
#include "engine/camera/world_mirror.h"
#include "engine/input_error.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace griplab::engine {
namespace {

/// The thumb's sensor against the mean of the other fingers' sensors, palm frame B.
HandPregraspGeometry pregrasp_geometry(const HandScene& scene) {
  const Eigen::Isometry3d T_B_W = scene.hand_pose_W().inverse();
  const auto& fingers = scene.card().fingers;
  Eigen::Vector3d thumb_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d others_B = Eigen::Vector3d::Zero();
  int thumbs = 0;
  for (std::size_t f = 0; f < fingers.size(); ++f) {
    const Eigen::Vector3d p_B = (T_B_W * scene.tactile_pose_W(static_cast<int>(f))).translation();
    if (fingers[f].name == "thumb") {
      thumb_B = p_B;
      ++thumbs;
    } else {
      others_B += p_B;
    }
  }
  if (thumbs != 1 || fingers.size() < 2) {
    throw InputError("grasp prediction needs a hand card with exactly one finger named \"thumb\" and at least "
                     "one other finger");
  }
  others_B /= static_cast<double>(fingers.size() - 1);
  HandPregraspGeometry g;
  g.centre_B = 0.5 * (thumb_B + others_B);
  g.axis_B = others_B - thumb_B;
  return g;
}

std::vector<BodyId> hand_bodies(const HandScene& scene) {
  std::vector<BodyId> bodies;
  for (int link = 0; link < scene.hand().num_links(); ++link) {
    const BodyId body = scene.hand().link_body(link);
    if (body.valid()) bodies.push_back(body);
  }
  return bodies;
}

/// Each hand link's hull points in the palm frame B.
std::vector<std::vector<Eigen::Vector3d>> link_points_B(const HandScene& scene, const std::vector<BodyId>& links) {
  const Eigen::Isometry3d T_B_W = scene.hand_pose_W().inverse();
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (const BodyId body : links) {
    const Eigen::Isometry3d T_B_L = T_B_W * collision_pose_W(scene.world(), body);
    std::vector<Eigen::Vector3d> points = hull_points(collision_surface(scene.world(), body));
    for (Eigen::Vector3d& p : points) p = T_B_L * p;
    out.push_back(std::move(points));
  }
  return out;
}

/// The object's points in the camera's frame; the frame itself into `out` with keep_frame.
std::vector<Eigen::Vector3d> camera_points_W(const HandScene& scene, const std::vector<BodyId>& hand,
                                             const GraspPredictionSettings& settings, std::uint64_t seed,
                                             HandPregrasp& out) {
  const CameraView& view = settings.camera;
  WorldMirror mirror(scene.world(), hand);
  out.camera.look_at(view.eye_W(), Eigen::Vector3d(view.aim_W.x(), view.aim_W.y(), 0.0));
  DepthFrame frame = capture_depth(mirror.scene(), out.camera);
  if (view.noise) frame = with_noise(frame, out.camera, DepthNoise{}, seed);
  out.object_ray_body = mirror.ray_body_of(scene.object_body());
  std::vector<Eigen::Vector3d> points = segmented_points_W(frame, out.camera, out.object_ray_body);
  if (settings.keep_frame) out.frame = std::move(frame);
  return points;
}

std::vector<Eigen::Vector3d> full_surface_W(const HandScene& scene) {
  std::vector<Eigen::Vector3d> points = hull_points(collision_surface(scene.world(), scene.object_body()));
  const Eigen::Isometry3d T_W_O = collision_pose_W(scene.world(), scene.object_body());
  for (Eigen::Vector3d& p : points) p = T_W_O * p;
  return points;
}

}  // namespace

HandPregrasp predict_hand_pregrasp(const HandSceneSpec& spec, const GraspPredictionSettings& settings, bool oracle,
                                   std::uint64_t seed) {
  HandSceneSpec automatic = spec;
  automatic.palm_pose.clear();
  automatic.palm_T_W_B.reset();
  const HandScene scene(automatic);
  const HandPregraspGeometry hand = pregrasp_geometry(scene);
  const std::vector<BodyId> links = hand_bodies(scene);

  HandPregrasp out;
  const std::vector<Eigen::Vector3d> points_W =
      oracle ? full_surface_W(scene) : camera_points_W(scene, links, settings, seed, out);
  if (!estimate_object(points_W, {}, settings.camera, oracle, scene.object_state().T_W_B.translation(), out)) return out;
  try {
    const PregraspClearance clearance(link_points_B(scene, links), 0.0, out.object.shape_W);
    const PalmPrediction p = predict_palm_grasp(out.object, hand, clearance, settings.search);
    record_choice(p, out);
    if (p.chosen) out.T_W_B = p.chosen->T_W_B;
  } catch (const std::invalid_argument& e) {
    out.no_grasp_reason = std::string("the object's points give no usable shape: ") + e.what();
  }
  return out;
}

}  // namespace griplab::engine
