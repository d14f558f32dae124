// The placement of several objects around a grasp target (engine/scene_placement.h), without a
// hand: every pair at least the margin apart by FCL surface distance, packed (the closest pair
// within 5 mm of the margin with no keep-out radius), outside the keep-out radius when there
// is one, the same for the same seed and different for another, and a clear error when there
// is no room.

#include "engine/bullet_object_shape.h"
#include "engine/input_error.h"
#include "engine/scene_placement.h"

#include <gtest/gtest.h>

namespace griplab::engine {
namespace {

constexpr double kMargin_m = 0.01;
constexpr double kPacked_m = 0.005;

ObjectSpec box(const Eigen::Vector3d& size) {
  ObjectSpec o;
  o.name = "box";
  o.shape = ShapeKind::box;
  o.size_m = size;
  return o;
}

struct Scene {
  ObjectSpec target_spec = box(Eigen::Vector3d(0.05, 0.05, 0.05));
  BulletObjectShape target_shape = build_object_shape(target_spec, 0.0);
  DistanceGeometry target_geometry{target_spec};
  std::vector<ObjectSpec> specs;
  std::vector<BulletObjectShape> shapes;
  std::vector<DistanceGeometry> geometry;

  explicit Scene(int others) {
    for (int i = 0; i < others; ++i) specs.push_back(box(Eigen::Vector3d(0.03 + 0.01 * i, 0.04, 0.02 + 0.005 * i)));
    for (const ObjectSpec& o : specs) {
      shapes.push_back(build_object_shape(o, 0.0));
      geometry.emplace_back(o);
    }
  }
  std::vector<TablePlacement> place(const PlacementRequest& request) const {
    std::vector<PlaceableObject> placeable;
    for (std::size_t i = 0; i < specs.size(); ++i) placeable.push_back({&shapes[i], &geometry[i], "box " + std::to_string(i)});
    return place_around(place_on_table(target_shape, 0.0), target_geometry, placeable, request);
  }
  /// Closest surface distance over every pair, the target included.
  double closest_pair_m(const std::vector<TablePlacement>& placed) const {
    std::vector<std::pair<const DistanceGeometry*, Eigen::Isometry3d>> all{
        {&target_geometry, place_on_table(target_shape, 0.0).T_W_O}};
    for (std::size_t i = 0; i < placed.size(); ++i) all.emplace_back(&geometry[i], placed[i].T_W_O);
    double closest = INFINITY;
    for (std::size_t i = 0; i < all.size(); ++i) {
      for (std::size_t j = i + 1; j < all.size(); ++j) {
        closest = std::min(closest, distance_m(*all[i].first, all[i].second, *all[j].first, all[j].second));
      }
    }
    return closest;
  }
};

TEST(ScenePlacement, PacksObjectsAtTheMarginAndNoCloser) {
  const Scene scene(6);
  const std::vector<TablePlacement> placed = scene.place({kMargin_m, 0.0, 42});
  ASSERT_EQ(placed.size(), 6u);
  const double closest = scene.closest_pair_m(placed);
  EXPECT_GE(closest, kMargin_m - 1e-12);
  EXPECT_LT(closest, kMargin_m + kPacked_m);
  for (const TablePlacement& p : placed) {
    EXPECT_NEAR(p.T_W_O.translation().z() + p.lo_W.z(), 0.0, 1e-12) << "rests on the table";
  }
}

TEST(ScenePlacement, KeepsOutOfTheRadiusAndDependsOnlyOnTheSeed) {
  const Scene scene(4);
  const std::vector<TablePlacement> a = scene.place({kMargin_m, 0.15, 1});
  const std::vector<TablePlacement> b = scene.place({kMargin_m, 0.15, 1});
  const std::vector<TablePlacement> c = scene.place({kMargin_m, 0.15, 2});
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].T_W_O.matrix(), b[i].T_W_O.matrix());
    const Eigen::Vector3d lo = a[i].T_W_O.translation() + a[i].lo_W;
    const Eigen::Vector3d hi = a[i].T_W_O.translation() + a[i].hi_W;
    const Eigen::Vector2d nearest = Eigen::Vector2d::Zero().cwiseMax(lo.head<2>()).cwiseMin(hi.head<2>());
    EXPECT_GE(nearest.norm(), 0.15 - 1e-12) << "box " << i << " reaches into the keep-out radius";
  }
  EXPECT_NE(a[0].T_W_O.matrix(), c[0].T_W_O.matrix());
}

TEST(ScenePlacement, NoRoomIsAnInputErrorNamingTheObject) {
  const Scene scene(1);
  try {
    (void)scene.place({kMargin_m, 2.0, 1});
    FAIL() << "placed beyond kMaxPlacementRadius_m";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"box 0\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace griplab::engine
