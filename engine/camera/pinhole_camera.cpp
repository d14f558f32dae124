#include "engine/camera/pinhole_camera.h"

#include "engine/field_check.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace griplab::engine {

PinholeIntrinsics PinholeIntrinsics::from_fov(int width, int height, double hfov_rad, double vfov_rad) {
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.fy = 0.5 * height / std::tan(0.5 * vfov_rad);
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  return k;
}

PinholeIntrinsics PinholeIntrinsics::azure_kinect_nfov() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  return from_fov(640, 576, 75.0 * kDeg, 65.0 * kDeg);
}

void PinholeCamera::look_at(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                            const Eigen::Vector3d& up_W) {
  const Eigen::Vector3d z = (target_W - eye_W).normalized();
  Eigen::Vector3d x = z.cross(up_W);
  if (x.norm() < 1e-9) throw std::invalid_argument("look_at: the view direction is parallel to up");
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // down the image
  T_W_C.linear().col(0) = x;
  T_W_C.linear().col(1) = y;
  T_W_C.linear().col(2) = z;
  T_W_C.translation() = eye_W;
}

Eigen::Vector3d PinholeCamera::ray_C(int u, int v) const {
  const PinholeIntrinsics& k = intrinsics;
  return {(u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0};
}

std::vector<std::string> PinholeCamera::validate() const {
  FieldCheck c("camera");
  const PinholeIntrinsics& k = intrinsics;
  c.require(k.width >= 1 && k.width <= 8192, "width", k.width, "must be in [1, 8192] px");
  c.require(k.height >= 1 && k.height <= 8192, "height", k.height, "must be in [1, 8192] px");
  c.positive("fx", k.fx);
  c.positive("fy", k.fy);
  c.require(std::isfinite(k.cx) && std::isfinite(k.cy), "cx", k.cx, "cx and cy must be finite");
  c.positive("near_m", near_m);
  c.require(far_m > near_m && std::isfinite(far_m), "far_m", far_m, "must be finite and > near_m");
  return std::move(c).problems();
}

}  // namespace griplab::engine
