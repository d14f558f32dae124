#include "engine/camera/cloud_normals.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace griplab::engine {
namespace {

constexpr int kLeastNeighbours = 5;

}  // namespace

OrientedCloud segmented_cloud(const DepthFrame& frame, const PinholeCamera& camera, int body, int radius_px) {
  const auto point_at = [&](int u, int v) { return camera.T_W_C * (frame.depth_m[frame.index(u, v)] * camera.ray_C(u, v)); };
  const auto seen = [&](int u, int v) {
    if (u < 0 || v < 0 || u >= frame.width || v >= frame.height) return false;
    const std::size_t i = frame.index(u, v);
    return frame.body[i] == body && std::isfinite(frame.depth_m[i]);
  };
  OrientedCloud cloud;
  const Eigen::Vector3d eye_W = camera.T_W_C.translation();
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      if (!seen(u, v)) continue;
      const Eigen::Vector3d p = point_at(u, v);
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
      int n = 0;
      for (int dv = -radius_px; dv <= radius_px; ++dv) {
        for (int du = -radius_px; du <= radius_px; ++du) {
          if (!seen(u + du, v + dv)) continue;
          const Eigen::Vector3d q = point_at(u + du, v + dv) - p;  // about p: well conditioned
          mean += q;
          second += q * q.transpose();
          ++n;
        }
      }
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      if (n >= kLeastNeighbours) {
        mean /= n;
        const Eigen::Matrix3d covariance = second / n - mean * mean.transpose();
        normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(0);
        if (normal.dot(eye_W - p) < 0.0) normal = -normal;
      }
      cloud.points_W.push_back(p);
      cloud.normals_W.push_back(normal);
    }
  }
  return cloud;
}

}  // namespace griplab::engine
