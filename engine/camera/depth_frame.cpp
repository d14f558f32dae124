#include "engine/camera/depth_frame.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace griplab::engine {

DepthFrame capture_depth(RayScene& scene, const PinholeCamera& camera) {
  if (const std::vector<std::string> bad = camera.validate(); !bad.empty()) {
    throw std::invalid_argument(bad.front());
  }
  const PinholeIntrinsics& k = camera.intrinsics;
  DepthFrame f;
  f.width = k.width;
  f.height = k.height;
  const auto pixels = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  f.depth_m.assign(pixels, std::numeric_limits<double>::quiet_NaN());
  f.body.assign(pixels, RayScene::kNoBody);
  f.normal_W.assign(pixels, Eigen::Vector3d::Zero());
  const Eigen::Matrix3d& R_WC = camera.T_W_C.linear();
  std::vector<Eigen::Vector3d> rays_W(static_cast<std::size_t>(k.width));
  std::vector<RayScene::Hit> hits(rays_W.size());
  for (int v = 0; v < k.height; ++v) {
    // z_C of every ray is 1, so the hit's ray parameter is its depth.
    for (int u = 0; u < k.width; ++u) rays_W[static_cast<std::size_t>(u)] = R_WC * camera.ray_C(u, v);
    scene.intersect(camera.T_W_C.translation(), rays_W, camera.near_m, camera.far_m, hits);
    for (int u = 0; u < k.width; ++u) {
      const RayScene::Hit& h = hits[static_cast<std::size_t>(u)];
      if (h.body == RayScene::kNoBody) continue;
      const std::size_t i = f.index(u, v);
      f.depth_m[i] = h.t;
      f.body[i] = h.body;
      f.normal_W[i] = h.normal_W;
    }
  }
  return f;
}

std::vector<Eigen::Vector3d> segmented_points_W(const DepthFrame& frame, const PinholeCamera& camera, int body) {
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const std::size_t i = frame.index(u, v);
      if (frame.body[i] != body || !std::isfinite(frame.depth_m[i])) continue;
      points.push_back(camera.T_W_C * (frame.depth_m[i] * camera.ray_C(u, v)));
    }
  }
  return points;
}

}  // namespace griplab::engine
