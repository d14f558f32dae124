// A depth camera over a simulated LEAP Hand scene (engine/camera/world_mirror.h): the mirror
// holds every body, the object's segmented points lie on its surface at its simulated pose
// (also after it has moved), the table is at z = 0, the hand's links are seen as the hand, and a
// cylinder is its 48-sided prism.

#include "engine/camera/depth_frame.h"
#include "engine/camera/world_mirror.h"
#include "engine/hand_scene.h"
#include "experiments/hand_card.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace griplab::engine {
namespace {

std::shared_ptr<const HandModel> leap_hand() {
  experiments::LoadedHand loaded = experiments::load_hand_card(GRIPLAB_SOURCE_DIR "/assets/hands/leap_hand.toml");
  auto m = std::make_shared<HandModel>();
  m->card = std::move(loaded.card);
  m->robot = std::move(loaded.robot);
  return m;
}

/// Distance of `p_W` from the surface of a box of `size` at `T_W_B` (0 on a face).
double box_surface_distance(const Eigen::Vector3d& p_W, const Eigen::Isometry3d& T_W_B, const Eigen::Vector3d& size) {
  const Eigen::Vector3d q = (T_W_B.inverse() * p_W).cwiseAbs() - 0.5 * size;
  const double outside = q.cwiseMax(0.0).norm();
  return outside > 0.0 ? outside : -q.maxCoeff();
}

/// A LEAP Hand over one 50 g object of `shape` and `size_m`.
HandSceneSpec leap_over(ShapeKind shape, const Eigen::Vector3d& size_m) {
  HandSceneSpec spec;
  spec.hand = leap_hand();
  spec.object.shape = shape;
  spec.object.size_m = size_m;
  spec.object.mass_kg = 0.05;
  return spec;
}

TEST(WorldMirror, TheCameraSeesTheSimulatedSceneWhereBulletHasIt) {
  HandSceneSpec spec = leap_over(ShapeKind::box, Eigen::Vector3d(0.05, 0.04, 0.06));
  spec.object_yaw_rad = 0.3;
  HandScene scene(spec);
  WorldMirror mirror(scene.world());
  const int object = mirror.ray_body_of(scene.object_body());
  ASSERT_NE(object, RayScene::kNoBody);
  EXPECT_EQ(mirror.body_of(object), scene.object_body());
  EXPECT_GT(mirror.scene().body_count(), 17) << "the table, the object and the hand's links";

  // From the side and above, so the palm above the box does not hide it all.
  PinholeCamera camera;
  const Eigen::Vector3d centre_W = scene.object_state().T_W_B.translation();
  camera.look_at(centre_W + Eigen::Vector3d(0.6, -0.4, 0.3), centre_W);
  const auto check = [&](const char* when) {
    mirror.update();
    const DepthFrame frame = capture_depth(mirror.scene(), camera);
    const std::vector<Eigen::Vector3d> cloud = segmented_points_W(frame, camera, object);
    ASSERT_GT(cloud.size(), 500u) << when;
    const Eigen::Isometry3d T_W_shape = scene.object_shape_pose_W();
    double worst = 0.0;
    for (const Eigen::Vector3d& p : cloud) worst = std::max(worst, std::abs(box_surface_distance(p, T_W_shape, spec.object.size_m)));
    EXPECT_LT(worst, 1e-5) << when << ": points off the simulated box";
    int table = 0, hand = 0;
    for (const int b : frame.body) {
      if (b == RayScene::kNoBody || b == object) continue;
      (mirror.body_of(b) == scene.world().table() ? table : hand) += 1;
    }
    EXPECT_GT(table, 1000) << when;
    EXPECT_GT(hand, 1000) << when;
    std::printf("[mirror] %s: object %zu points within %.1e m of its faces; table %d, hand %d pixels\n", when,
                cloud.size(), worst, table, hand);
  };
  check("at the start");
  // Push the box sideways along the table for 0.2 s, then look again.
  for (int k = 0; k < 200; ++k) {
    scene.set_hand_target(scene.initial_hand_pose_W());
    scene.apply_object_force(Eigen::Vector3d(0.0, 0.4, 0.0));
    scene.step();
  }
  ASSERT_GT((scene.object_state().T_W_B.translation() - centre_W).norm(), 0.003) << "the box did not move";
  check("after it moved");
}

// A standing cylinder is drawn as a 48-sided prism: every point it shows lies between the prism's
// flats and the true surface, at most r (1 - cos(pi / 48)) inside the true radius.
TEST(WorldMirror, ACylinderIsItsPrismWithinTheFlatsDepth) {
  HandScene scene(leap_over(ShapeKind::cylinder, Eigen::Vector3d(0.025, 0.0, 0.07)));
  WorldMirror mirror(scene.world());
  mirror.update();
  PinholeCamera camera;
  const Eigen::Vector3d centre_W = scene.object_state().T_W_B.translation();
  camera.look_at(centre_W + Eigen::Vector3d(0.45, -0.45, 0.0), centre_W);  // level: under the palm
  const std::vector<Eigen::Vector3d> cloud =
      segmented_points_W(capture_depth(mirror.scene(), camera), camera, mirror.ray_body_of(scene.object_body()));
  ASSERT_GT(cloud.size(), 500u);
  const double r = 0.025, h = 0.07;
  const double flats_m = r * (1.0 - std::cos(std::numbers::pi / 48.0));
  const Eigen::Isometry3d T_shape_W = scene.object_shape_pose_W().inverse();
  for (const Eigen::Vector3d& p_W : cloud) {
    const Eigen::Vector3d p = T_shape_W * p_W;  // the shape frame: axis along z, centred
    const double radial = std::hypot(p.x(), p.y());
    const bool on_cap = std::abs(std::abs(p.z()) - 0.5 * h) < 1e-6;
    if (on_cap) {
      ASSERT_LE(radial, r + 1e-6);
    } else {
      ASSERT_LE(radial, r + 1e-6);
      ASSERT_GE(radial, r - flats_m - 1e-6) << p.transpose();
    }
  }
}

}  // namespace
}  // namespace griplab::engine
