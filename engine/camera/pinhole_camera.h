#pragma once
// A pinhole depth camera: intrinsics, pose, range, and the ray through each pixel.
//
// Frames: C is the camera's optical frame (z_C along the optical axis, out of the lens; x_C to
// the right of the image, y_C down it), W the world. Pixel (u, v) has its centre at
// (u + 0.5, v + 0.5) in image coordinates, u along x_C, v along y_C; its ray leaves the optical
// centre along d_C = ((u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy, 1). Depth is the z_C coordinate
// of the hit point (what a time-of-flight camera's depth image stores), not the ray length.
//
// Defaults: the Azure Kinect depth camera in its NFOV unbinned mode, 640 x 576 pixels over a
// 75 x 65 degree field of view, operating range 0.5-3.86 m (Microsoft, Azure Kinect DK hardware
// specification, "Depth camera supported operating modes").

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace griplab::engine {

struct PinholeIntrinsics {
  int width = 640;
  int height = 576;
  double fx = 0.0;  ///< focal lengths [px]
  double fy = 0.0;
  double cx = 0.0;  ///< principal point [px]
  double cy = 0.0;

  /// The intrinsics of an ideal camera whose image spans `hfov_rad` x `vfov_rad`, principal
  /// point at the image centre.
  [[nodiscard]] static PinholeIntrinsics from_fov(int width, int height, double hfov_rad, double vfov_rad);
  /// Azure Kinect NFOV unbinned (header).
  [[nodiscard]] static PinholeIntrinsics azure_kinect_nfov();
};

struct PinholeCamera {
  PinholeIntrinsics intrinsics = PinholeIntrinsics::azure_kinect_nfov();
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();  ///< optical frame C in the world
  double near_m = 0.5;   ///< no depth closer than this (along z_C) [m]
  double far_m = 3.86;   ///< nor farther [m]

  /// Places the camera at `eye_W` looking at `target_W`, `up_W` pointing up the image (-y_C).
  void look_at(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
               const Eigen::Vector3d& up_W = Eigen::Vector3d::UnitZ());
  /// The ray through pixel (u, v), camera frame, with z_C = 1 (so depth = ray parameter).
  [[nodiscard]] Eigen::Vector3d ray_C(int u, int v) const;
  /// Every bad field, named "camera.<key> = <value>: ...".
  [[nodiscard]] std::vector<std::string> validate() const;
};

}  // namespace griplab::engine
