#pragma once
// Where the grasp prediction's camera stands: an Azure Kinect NFOV depth camera
// (camera/pinhole_camera.h) with its noise model (camera/depth_noise.h), at `distance_m` from
// its aim point on the table, `elevation_rad` above the horizontal, `azimuth_rad` about world z
// from +x (the keys camera.*).

#include <Eigen/Core>

#include <string>
#include <vector>

namespace griplab::engine {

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

}  // namespace griplab::engine
