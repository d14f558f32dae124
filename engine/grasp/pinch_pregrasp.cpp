#include "engine/grasp/pinch_pregrasp.h"

#include "engine/camera/cloud_normals.h"
#include "engine/camera/depth_noise.h"
#include "engine/convex_decomposition.h"

#include <stdexcept>

namespace griplab::engine {
namespace {

constexpr double kTableHalfSize_m = 2.0;
constexpr double kTableThickness_m = 0.01;
constexpr double kWaitingHeight_m = 1.0;

/// The object's points and estimated normals as the camera sees it on the table; the frame
/// into `out` with keep_frame.
OrientedCloud camera_cloud(const PinchScene& scene, const GraspPredictionSettings& settings, std::uint64_t seed,
                           PinchPregraspResult& out) {
  const CameraView& view = settings.camera;
  RayScene rays;
  const int table = rays.add_box(Eigen::Vector3d(2.0 * kTableHalfSize_m, 2.0 * kTableHalfSize_m, kTableThickness_m));
  rays.set_pose(table, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -0.5 * kTableThickness_m)));
  const int object = rays.add_body(scene.object_surface_B());
  rays.set_pose(object, scene.object_state().T_W_B);
  out.camera.look_at(view.eye_W(), Eigen::Vector3d(view.aim_W.x(), view.aim_W.y(), 0.0));
  DepthFrame frame = capture_depth(rays, out.camera);
  if (view.noise) frame = with_noise(frame, out.camera, DepthNoise{}, seed);
  out.object_ray_body = object;
  OrientedCloud cloud = segmented_cloud(frame, out.camera, object);
  if (settings.keep_frame) out.frame = std::move(frame);
  return cloud;
}

/// The object's convex hull vertices, world frame, each with the area-weighted mean normal of
/// its faces.
OrientedCloud full_surface(const PinchScene& scene) {
  const Eigen::Isometry3d T_W_B = scene.object_state().T_W_B;
  std::vector<Eigen::Vector3d> points = hull_points(scene.object_surface_B());
  for (Eigen::Vector3d& p : points) p = T_W_B * p;
  const TriangleMesh hull = convex_hull_mesh(points);
  OrientedCloud cloud;
  cloud.points_W = hull.vertices_m;
  cloud.normals_W.assign(hull.vertices_m.size(), Eigen::Vector3d::Zero());
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices_m[t[0]];
    const Eigen::Vector3d n = (hull.vertices_m[t[1]] - a).cross(hull.vertices_m[t[2]] - a);  // 2 x area
    for (const auto i : t) cloud.normals_W[i] += n;
  }
  for (Eigen::Vector3d& n : cloud.normals_W) n.normalize();
  return cloud;
}

}  // namespace

PinchPregraspResult predict_pinch_pregrasp(const SceneSpec& spec, const GraspPredictionSettings& settings, bool oracle,
                                           std::uint64_t seed) {
  const CameraView& camera = settings.camera;
  // The view before the gripper comes in: the jaw waits 1 m above the table, wide open (so an
  // object wider than the jaw along world x is still seen rather than refused).
  SceneSpec waiting = spec;
  waiting.pregrasp = PinchPregrasp{Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, kWaitingHeight_m)),
                                   spec.hand.max_opening_m};
  const PinchScene scene(waiting);
  PinchPregraspResult out;
  try {
    const OrientedCloud cloud = oracle ? full_surface(scene) : camera_cloud(scene, settings, seed, out);
    if (!estimate_object(cloud.points_W, cloud.normals_W, camera, oracle, scene.object_state().T_W_B.translation(), out)) {
      return out;
    }
    const JawGeometry jaw = JawGeometry::of(spec.hand, spec.hand_clearance_m);
    PregraspClearance clearance(jaw.pads_H(jaw.max_opening_m), 0.0, out.object.shape_W);
    const PinchPrediction p = predict_pinch_grasp(out.object, jaw, clearance, settings.search);
    record_choice(p, out);
    if (p.chosen) out.pregrasp = p.chosen->pregrasp;
  } catch (const std::invalid_argument& e) {
    out.no_grasp_reason = std::string("the object's points give no usable shape: ") + e.what();
  }
  return out;
}

}  // namespace griplab::engine
