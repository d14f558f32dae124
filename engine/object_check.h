#pragma once
// An object checked before any trial runs: its mesh loaded, validated and turned into its
// collision shape exactly as a trial will (bullet_object_shape.h), so a bad mesh is an input
// error at `griplab check` and at the start of `griplab run`, not a sweep of invalid trials.

#include "engine/object_spec.h"

#include <Eigen/Core>

#include <cstddef>

namespace griplab::engine {

struct ObjectSummary {
  std::size_t triangles = 0;                              ///< of the mesh; 0 for primitives
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();     ///< bounding box, in metres
  double volume_m3 = 0.0;
  int collision_parts = 1;                                ///< convex pieces
};

/// Builds the object's collision shape with contact margin `margin_m` and describes it.
/// Throws InputError for an unusable mesh or size (the message names the mesh file).
[[nodiscard]] ObjectSummary check_object(const ObjectSpec& spec, double margin_m);

}  // namespace griplab::engine
