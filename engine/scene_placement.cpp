#include "engine/scene_placement.h"

#include "engine/input_error.h"
#include "engine/random.h"

#include <cmath>
#include <numbers>

namespace griplab::engine {
namespace {

constexpr double kGoldenAngle_rad = std::numbers::pi * (3.0 - 2.2360679774997896964);  // 137.5 deg

/// `p` moved so that its centre of mass lies above (x, y).
TablePlacement moved_to(TablePlacement p, double x, double y) {
  const Eigen::Vector3d shift(x - p.T_W_B.translation().x(), y - p.T_W_B.translation().y(), 0.0);
  p.T_W_O.translation() += shift;
  p.T_W_B.translation() += shift;
  return p;
}

/// Radius of the placed shape's horizontal bounding circle about its centre of mass.
double horizontal_radius(const TablePlacement& p) {
  const Eigen::Vector2d com = (p.T_W_B.translation() - p.T_W_O.translation()).head<2>();
  const Eigen::Vector2d corner = (p.hi_W.head<2>() - com).cwiseMax((com - p.lo_W.head<2>()));
  return corner.norm();
}

}  // namespace

std::vector<TablePlacement> place_around(const TablePlacement& target,
                                         const DistanceGeometry& target_geometry,
                                         const std::vector<PlaceableObject>& others,
                                         const PlacementRequest& request) {
  Rng rng(request.seed);
  const double theta0 = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const Eigen::Vector2d axis = target.T_W_B.translation().head<2>();
  std::vector<const DistanceGeometry*> placed_geometry{&target_geometry};
  std::vector<TablePlacement> placed{target};
  std::vector<TablePlacement> out;
  for (const PlaceableObject& o : others) {
    const TablePlacement at_origin = place_on_table(*o.shape, rng.uniform(0.0, 2.0 * std::numbers::pi));
    const double r_min = request.keep_out_radius_m + horizontal_radius(at_origin);
    bool found = false;
    for (long k = 0; !found; ++k) {
      const double r = r_min + static_cast<double>(k) * kSpiralStep_m;
      if (r > kMaxPlacementRadius_m) {
        throw InputError("scene.other_objects: no room on the table for \"" + o.name +
                         "\" within " + std::to_string(kMaxPlacementRadius_m) + " m of the target");
      }
      const double theta = theta0 + static_cast<double>(k) * kGoldenAngle_rad;
      const TablePlacement candidate =
          moved_to(at_origin, axis.x() + r * std::cos(theta), axis.y() + r * std::sin(theta));
      found = true;
      for (std::size_t i = 0; found && i < placed.size(); ++i) {
        found = distance_m(*o.geometry, candidate.T_W_O, *placed_geometry[i], placed[i].T_W_O) >= request.margin_m;
      }
      if (found) {
        placed.push_back(candidate);
        placed_geometry.push_back(o.geometry);
        out.push_back(candidate);
      }
    }
  }
  return out;
}

}  // namespace griplab::engine
