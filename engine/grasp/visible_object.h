#pragma once
// What one view of an object standing on a table tells about it: the input of grasp prediction
// (TacDexGrasp Algorithm 1 starts from "a single-view segmented object point cloud" and the
// table plane; nothing from the object's card).
//
// Footprint frame F: z_F the table's normal (world up), x_F along the principal axis of the
// points' horizontal coordinates (the largest eigenvector of their 2 x 2 covariance), y_F =
// z_F x x_F; origin on the table under the centre of the completed points' bounds in F.
//
// Completion (with a viewpoint): a single view misses the object's back. The estimate adds the
// points turned half a turn about a vertical axis (exact for objects with that symmetry:
// boxes, cylinders, spheres, most household objects), then every point's projection onto the
// table (the object stands on what it covers). Its hull is the object's shape for collision
// checks. The axis: across the line of sight (horizontal, from the camera), midway between
// the visible points' extremes; along it, midway too, or farther from the camera when the
// object would then be shallower than it is wide. The view of a round object from above ends
// at its silhouette, short of its far side (a sphere seen from 50 degrees above the horizontal
// shows 0.77 R beyond its centre, not R), and the "as deep as wide" rule puts the axis at its
// centre; a box whose top is in view shows its far edge, and is kept as deep as it is wide.
// A camera also loses the pixels at an object's silhouette (depth edges, grazing incidence:
// camera/depth_noise.h), so the completed points are moved `edge_allowance_m` further out from
// the axis, horizontally. Without a viewpoint the points are taken as the whole surface (a mesh known in full: the
// oracle grasp).
//
// Centre of mass estimate: F's origin raised to half the top height.

#include <Eigen/Geometry>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace griplab::engine {

/// Fewer visible points than this give no estimate.
inline constexpr std::size_t kMinVisiblePoints = 30;

struct VisibleObject {
  Eigen::Isometry3d T_W_F = Eigen::Isometry3d::Identity();
  Eigen::Vector2d half_extent_F = Eigen::Vector2d::Zero();  ///< of the completed points along x_F, y_F [m]
  double top_z_m = 0.0;                                     ///< highest point, world z [m]
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();     ///< of the finite input points
  Eigen::Vector3d com_estimate_W = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> shape_W;                     ///< completed (or given) points
  /// Per point of shape_W, its surface normal where one was given (turned with a turned
  /// point), zero where unknown (the table projections, or no normals given).
  std::vector<Eigen::Vector3d> shape_normals_W;
  std::size_t points_used = 0;                              ///< finite points above the table
  bool completed = false;                                   ///< from one view: its back is a guess
};

struct VisibleObjectEstimate {
  std::optional<VisibleObject> object;
  std::string problem;  ///< why there is no estimate ("" with one)
};

/// Estimates the object from `points_W` (non-finite points and points below the table are
/// skipped and counted out) standing on the table at height `table_z_m`, seen from `eye_W`
/// (completed, header) or known in full (no eye). `normals_W`, if not empty, has one normal
/// per point (zero: unknown).
[[nodiscard]] VisibleObjectEstimate estimate_visible_object(std::span<const Eigen::Vector3d> points_W,
                                                            double table_z_m,
                                                            const std::optional<Eigen::Vector3d>& eye_W,
                                                            double edge_allowance_m = 0.0,
                                                            std::span<const Eigen::Vector3d> normals_W = {});

/// Width of `points` along the horizontal unit direction `d_W` (max - min of p . d) [m].
[[nodiscard]] double width_along(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& d_W);

}  // namespace griplab::engine
