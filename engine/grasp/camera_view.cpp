#include "engine/grasp/camera_view.h"

#include "engine/camera/pinhole_camera.h"
#include "engine/field_check.h"

#include <cmath>
#include <numbers>

namespace griplab::engine {

Eigen::Vector3d CameraView::eye_W() const {
  const Eigen::Vector3d towards_eye(std::cos(elevation_rad) * std::cos(azimuth_rad),
                                    std::cos(elevation_rad) * std::sin(azimuth_rad), std::sin(elevation_rad));
  return Eigen::Vector3d(aim_W.x(), aim_W.y(), 0.0) + distance_m * towards_eye;
}

double CameraView::edge_allowance_m() const {
  return kEdgeAllowance_px * distance_m / PinholeIntrinsics::azure_kinect_nfov().fx;
}

std::vector<std::string> CameraView::validate() const {
  FieldCheck c("camera");
  c.require(distance_m >= 0.5 && distance_m <= 3.86, "distance_m", distance_m,
            "must be within the depth range [0.5, 3.86] m");
  c.require(elevation_rad >= 0.1 && elevation_rad <= 0.5 * std::numbers::pi, "elevation_rad", elevation_rad,
            "must be in [0.1, pi/2] rad (looking down at the table)");
  c.require(std::abs(azimuth_rad) <= 4.0 * std::numbers::pi, "azimuth_rad", azimuth_rad, "must be within +-4 pi");
  c.require(std::abs(aim_W.x()) <= 1.0, "aim_x_m", aim_W.x(), "must be within 1 m of the target");
  c.require(std::abs(aim_W.y()) <= 1.0, "aim_y_m", aim_W.y(), "must be within 1 m of the target");
  return std::move(c).problems();
}

}  // namespace griplab::engine
