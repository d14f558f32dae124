#pragma once
// Several objects on one table: the grasp target and the others around it.
// Internal to engine/ (it takes Bullet shapes).
//
// The grasp target rests with its centre of mass above the origin (table_placement.h). Each
// other object, in order, gets a yaw drawn uniformly from [0, 2 pi) and is tried at the points
// of a spiral about the target's axis, at angle theta0 + k * 137.5 deg and radius
// r_min + k * kSpiralStep_m (theta0 drawn once per scene), where r_min puts its horizontal
// bounding circle just outside `keep_out_radius_m` (room for the hand). It takes the first
// point whose surface distance (FCL, distance_geometry.h) to every object already placed is at
// least `margin_m`. The draws come from one generator seeded with `seed`, so a trial's scene
// is a function of its seed.

#include "engine/bullet_object_shape.h"
#include "engine/distance_geometry.h"
#include "engine/table_placement.h"

#include <cstdint>
#include <vector>

namespace griplab::engine {

inline constexpr double kSpiralStep_m = 0.002;
/// No object is placed farther than this from the target [m]: beyond it placement fails.
inline constexpr double kMaxPlacementRadius_m = 1.0;

struct PlacementRequest {
  double margin_m = 0.01;
  double keep_out_radius_m = 0.12;
  std::uint64_t seed = 0;
};

struct PlaceableObject {
  const BulletObjectShape* shape = nullptr;
  const DistanceGeometry* geometry = nullptr;
  std::string name;  ///< for messages
};

/// The others' placements, in order. Throws InputError naming the object that finds no room
/// within kMaxPlacementRadius_m.
[[nodiscard]] std::vector<TablePlacement> place_around(const TablePlacement& target,
                                                       const DistanceGeometry& target_geometry,
                                                       const std::vector<PlaceableObject>& others,
                                                       const PlacementRequest& request);

}  // namespace griplab::engine
