#pragma once
// One body's points from a depth frame (depth_frame.h) with estimated surface normals: the
// normal of the plane fitted to the body's points within a square window of pixels around
// each (the eigenvector of the smallest eigenvalue of their covariance), turned towards the
// camera. Estimated from the measured depths alone, as a grasp planner sees them; the frame's
// own normal_W is the ray caster's exact one.

#include "engine/camera/depth_frame.h"

#include <Eigen/Core>

#include <vector>

namespace griplab::engine {

struct OrientedCloud {
  std::vector<Eigen::Vector3d> points_W;
  std::vector<Eigen::Vector3d> normals_W;  ///< unit; zero where fewer than 5 neighbours
};

/// The points of `body` with a finite depth, in segmented_points_W's order, and their normals
/// from the window of `radius_px` pixels about each.
[[nodiscard]] OrientedCloud segmented_cloud(const DepthFrame& frame, const PinholeCamera& camera, int body,
                                            int radius_px = 3);

}  // namespace griplab::engine
