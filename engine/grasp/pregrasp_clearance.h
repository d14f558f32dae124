#pragma once
// How far a hand at its pre-grasp posture stays from the table and from one object (FCL: GJK
// and EPA through libccd), for collision-checking grasp candidates (TacDexGrasp Algorithm 1:
// a pre-grasp that "remains a margin with the object").
//
// Geometry, all convex so that containment counts as contact:
//   - each hand link: the convex hull of its collision surface, fixed in the palm frame B (a
//     link does not move relative to the palm at one posture);
//   - the table: the half-space below its top, as a 4 x 4 x 0.2 m slab under z = table height;
//   - the object: the convex hull of given points, world frame.
// A hull holds what it is built from, so a clearance found here is never more than the true one.
// FCL stays in the implementation.

#include "engine/camera/ray_scene.h"

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace griplab::engine {

/// Points whose convex hull holds `surface`: its vertices, and each sphere as 200 points on a
/// sphere 1.5 % larger (their hull holds the sphere). Frame B of the surface.
[[nodiscard]] std::vector<Eigen::Vector3d> hull_points(const RayBodyGeometry& surface);

class PregraspClearance {
 public:
  /// `links_B`: per hand link, points whose hull holds it, palm frame B (a link with fewer than
  /// 4 points, or flat, is left out). `object_W`: the object's points, world frame. Throws
  /// std::invalid_argument if the object's points span no volume or nothing is left of the hand.
  PregraspClearance(const std::vector<std::vector<Eigen::Vector3d>>& links_B, double table_z_m,
                    const std::vector<Eigen::Vector3d>& object_W);
  ~PregraspClearance();
  PregraspClearance(PregraspClearance&&) noexcept;
  PregraspClearance& operator=(PregraspClearance&&) noexcept;

  /// Smallest distance from any link to the table or the object with the palm at T_W_B [m];
  /// 0 when something touches or overlaps.
  [[nodiscard]] double clearance_m(const Eigen::Isometry3d& T_W_B) const;
  /// True when every link is more than `margin_m` from both (stops at the first that is not;
  /// links whose bounding spheres are that far apart are not queried).
  [[nodiscard]] bool clear_of(const Eigen::Isometry3d& T_W_B, double margin_m) const;
  [[nodiscard]] int link_count() const;
  /// Replaces the hand's links (a jaw at another opening), keeping table and object. Throws
  /// as the constructor does when nothing is left of the hand.
  void set_links(const std::vector<std::vector<Eigen::Vector3d>>& links_B);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace griplab::engine
