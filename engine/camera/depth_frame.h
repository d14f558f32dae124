#pragma once
// What a ray-cast depth camera sees (pinhole_camera.h, ray_scene.h): per pixel, row-major
// (index v * width + u), the depth along z_C [m] (NaN: no return within the camera's range),
// the body hit (RayScene::kNoBody for none: the segmentation image) and the unit surface
// normal, world axes. With noise (depth_noise.h) depth is the measured one and a dropped pixel
// is NaN with its body kept, so a segmentation stays what the scene holds.

#include "engine/camera/pinhole_camera.h"
#include "engine/camera/ray_scene.h"

#include <Eigen/Core>

#include <vector>

namespace griplab::engine {

struct DepthFrame {
  int width = 0;
  int height = 0;
  std::vector<double> depth_m;
  std::vector<int> body;
  std::vector<Eigen::Vector3d> normal_W;

  [[nodiscard]] std::size_t index(int u, int v) const {
    return static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u);
  }
};

/// Casts every pixel's ray through `scene` (one coherent ray stream per image row).
[[nodiscard]] DepthFrame capture_depth(RayScene& scene, const PinholeCamera& camera);

/// The points of `body` that the frame saw with a finite depth, world frame [m].
[[nodiscard]] std::vector<Eigen::Vector3d> segmented_points_W(const DepthFrame& frame, const PinholeCamera& camera,
                                                              int body);

}  // namespace griplab::engine
