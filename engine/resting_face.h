#pragma once
// The face a rigid convex body rests on when set down on a level table.
//
// A body rests stably on a face of its convex hull when its centre of mass, projected along
// the face normal, falls inside the face's support polygon: the convex hull of every hull
// vertex lying in the face's plane (within a tolerance, so that a scan's triangulated flat
// base counts as one face). The further inside, the larger the tilt it survives; a centre of
// mass a few hundredths of a millimetre inside an edge is stable in exact arithmetic but tips
// over at the first disturbance (a contact margin, one solver step's drift).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace griplab::engine {

struct RestingFace {
  Eigen::Vector3d normal = -Eigen::Vector3d::UnitZ();  ///< outward unit normal (mesh frame)
  std::vector<Eigen::Vector3d> support_points_m;       ///< corners of the support polygon
  /// Distance of the projected centre of mass inside the support polygon's nearest edge [m]
  /// (negative: outside, the body tips off this face).
  double stability_margin_m = 0.0;
};

struct RestingFaceSettings {
  /// Hull vertices within this distance of a face's plane belong to its support polygon [m].
  double coplanar_tolerance_m = 1e-4;
  /// Faces with at least this stability margin count as stable [m]: twice the coplanarity
  /// tolerance. The YCB peach's face below its centre of mass as one triangle (0.03 mm) is
  /// not; the faces the LGC meshes and the YCB scans rest on have 0.24 mm or more.
  double min_stability_margin_m = 2e-4;
};

/// The smallest rotation that turns a face with outward normal `normal` (unit) to face down
/// (-z): applied to the body, it lies level on that face.
[[nodiscard]] Eigen::Matrix3d levelling_rotation(const Eigen::Vector3d& normal);

/// The stable face of the convex hull of `points_m` whose normal is closest to `down` (the
/// direction the body was scanned or placed in, unit), for a centre of mass at `com_m`. If no
/// face has the required margin, the face with the largest margin. Throws
/// std::invalid_argument if the points span no volume.
[[nodiscard]] RestingFace resting_face(const std::vector<Eigen::Vector3d>& points_m,
                                       const Eigen::Vector3d& com_m, const Eigen::Vector3d& down,
                                       const RestingFaceSettings& settings = {});

}  // namespace griplab::engine
