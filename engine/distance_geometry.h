#pragma once
// An object's collision geometry for FCL distance queries (the placement of several objects on
// one table; later, grasp candidates against the scene). FCL stays in the implementation.
//
// The geometry is in the object's shape frame O (object_spec.h): FCL's box, sphere and
// cylinder for the primitives (the same sizes, centred, cylinder axis z), and for a mesh a
// bounding-volume hierarchy (OBB-RSS) of its triangles as imported, so distances are to the
// scan's surface rather than to its collision hulls.

#include "engine/object_spec.h"

#include <Eigen/Geometry>

#include <memory>

namespace griplab::engine {

class DistanceGeometry {
 public:
  /// Throws InputError for a mesh that cannot be loaded.
  explicit DistanceGeometry(const ObjectSpec& spec);
  ~DistanceGeometry();
  DistanceGeometry(const DistanceGeometry&);
  DistanceGeometry& operator=(const DistanceGeometry&);

  /// Distance between the surfaces of `a` at pose T_W_Oa and `b` at T_W_Ob [m]; 0 when they
  /// touch or overlap.
  friend double distance_m(const DistanceGeometry& a, const Eigen::Isometry3d& T_W_Oa,
                           const DistanceGeometry& b, const Eigen::Isometry3d& T_W_Ob);

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;  ///< immutable, shared by copies
};

/// The distance of the friend declaration above, at namespace scope.
[[nodiscard]] double distance_m(const DistanceGeometry& a, const Eigen::Isometry3d& T_W_Oa,
                                const DistanceGeometry& b, const Eigen::Isometry3d& T_W_Ob);

}  // namespace griplab::engine
