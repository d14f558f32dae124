// The ray-cast depth camera (engine/camera/): depths of a plane, a sphere and a turned box
// against the closed-form ray distances, normals and segmentation, the noise model's
// statistics and dropouts, and the centre of a sphere fitted to its visible points.

#include "engine/camera/depth_frame.h"
#include "engine/camera/depth_noise.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

namespace griplab::engine {
namespace {

constexpr double kDepthTolerance_m = 1e-6;

PinholeCamera small_camera(int width = 64, int height = 48) {
  PinholeCamera c;
  c.intrinsics = PinholeIntrinsics::from_fov(width, height, 60.0 * std::numbers::pi / 180.0,
                                             46.0 * std::numbers::pi / 180.0);
  c.near_m = 0.1;
  c.far_m = 5.0;
  return c;
}

/// The ray of pixel (u, v) in the world, unit length, and its cosine with the optical axis.
Eigen::Vector3d ray_W(const PinholeCamera& c, int u, int v) { return (c.T_W_C.linear() * c.ray_C(u, v)).normalized(); }

/// The smallest t >= 0 with |o + t d - centre| = r (d unit), if any.
std::optional<double> sphere_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& centre,
                                 double r) {
  const Eigen::Vector3d m = o - centre;
  const double b = m.dot(d);
  const double disc = b * b - (m.squaredNorm() - r * r);
  if (disc < 0.0) return std::nullopt;
  return -b - std::sqrt(disc);
}

/// Slab intersection of a ray with an oriented box (T_W_B, full extents `size`).
std::optional<double> box_hit(const Eigen::Vector3d& o_W, const Eigen::Vector3d& d_W, const Eigen::Isometry3d& T_W_B,
                              const Eigen::Vector3d& size) {
  const Eigen::Vector3d o = T_W_B.inverse() * o_W;
  const Eigen::Vector3d d = T_W_B.linear().transpose() * d_W;
  double lo = -1e300, hi = 1e300;
  for (int a = 0; a < 3; ++a) {
    const double t1 = (-0.5 * size[a] - o[a]) / d[a];
    const double t2 = (0.5 * size[a] - o[a]) / d[a];
    lo = std::max(lo, std::min(t1, t2));
    hi = std::min(hi, std::max(t1, t2));
  }
  if (lo > hi || hi < 0.0) return std::nullopt;
  return lo;
}

TEST(DepthCamera, AzureKinectDefaultsSpanItsFieldOfView) {
  const PinholeIntrinsics k = PinholeIntrinsics::azure_kinect_nfov();
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 576);
  EXPECT_NEAR(2.0 * std::atan(0.5 * k.width / k.fx) * 180.0 / std::numbers::pi, 75.0, 1e-12);
  EXPECT_NEAR(2.0 * std::atan(0.5 * k.height / k.fy) * 180.0 / std::numbers::pi, 65.0, 1e-12);
  PinholeCamera c;
  EXPECT_TRUE(c.validate().empty());
  c.far_m = 0.4;
  ASSERT_EQ(c.validate().size(), 1u);
  EXPECT_NE(c.validate()[0].find("camera.far_m"), std::string::npos);
}

TEST(DepthCamera, APlaneSeenFromAboveIsAtItsDistanceEverywhere) {
  RayScene scene;
  const int table = scene.add_box(Eigen::Vector3d(4.0, 4.0, 0.1));
  scene.set_pose(table, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -0.05)));  // top face z = 0
  PinholeCamera c = small_camera();
  c.look_at(Eigen::Vector3d(0.1, -0.2, 0.8), Eigen::Vector3d(0.1, -0.2, 0.0), Eigen::Vector3d::UnitY());
  const DepthFrame f = capture_depth(scene, c);
  for (std::size_t i = 0; i < f.depth_m.size(); ++i) {
    ASSERT_NEAR(f.depth_m[i], 0.8, kDepthTolerance_m) << i;
    ASSERT_EQ(f.body[i], table);
    ASSERT_LT((f.normal_W[i] - Eigen::Vector3d::UnitZ()).norm(), 1e-6);
  }
}

TEST(DepthCamera, SphereAndTurnedBoxDepthsAreTheClosedFormRayDistances) {
  RayScene scene;
  const Eigen::Vector3d centre(0.05, 0.0, 0.1);
  const double r = 0.04;
  const int sphere = scene.add_sphere(r);
  scene.set_pose(sphere, Eigen::Isometry3d(Eigen::Translation3d(centre)));
  const Eigen::Vector3d size(0.06, 0.03, 0.05);
  Eigen::Isometry3d T_W_box = Eigen::Isometry3d::Identity();
  T_W_box.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
  T_W_box.translation() = Eigen::Vector3d(-0.06, 0.02, 0.08);
  const int box = scene.add_box(size);
  scene.set_pose(box, T_W_box);
  PinholeCamera c = small_camera(192, 144);
  c.look_at(Eigen::Vector3d(0.0, -0.5, 0.45), Eigen::Vector3d(0.0, 0.0, 0.09));
  const DepthFrame f = capture_depth(scene, c);
  int sphere_pixels = 0, box_pixels = 0;
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = f.index(u, v);
      const Eigen::Vector3d d = ray_W(c, u, v);
      const Eigen::Vector3d o = c.T_W_C.translation();
      const std::optional<double> ts = sphere_hit(o, d, centre, r);
      const std::optional<double> tb = box_hit(o, d, T_W_box, size);
      const double cos_axis = d.dot(c.T_W_C.linear().col(2));
      std::optional<double> t;
      int expected = RayScene::kNoBody;
      if (ts && (!tb || *ts < *tb)) { t = ts; expected = sphere; }
      else if (tb) { t = tb; expected = box; }
      // Rays that graze an edge within float precision may go either way: skip them.
      if (ts && tb && std::abs(*ts - *tb) < 1e-5) continue;
      ASSERT_EQ(f.body[i], expected) << u << ", " << v;
      if (!t) continue;
      ASSERT_NEAR(f.depth_m[i], *t * cos_axis, kDepthTolerance_m) << u << ", " << v;
      const Eigen::Vector3d p = o + *t * d;
      if (expected == sphere) {
        ++sphere_pixels;
        ASSERT_LT((f.normal_W[i] - (p - centre).normalized()).norm(), 1e-4);
      } else {
        ++box_pixels;
        // The face hit: the box axis along which the point lies on the surface.
        const Eigen::Vector3d p_B = T_W_box.inverse() * p;
        Eigen::Index face = 0;
        (p_B.cwiseAbs() - 0.5 * size).maxCoeff(&face);
        const Eigen::Vector3d n_W = T_W_box.linear().col(face) * (p_B[face] > 0.0 ? 1.0 : -1.0);
        ASSERT_LT((f.normal_W[i] - n_W).norm(), 1e-5) << u << ", " << v;
      }
    }
  }
  EXPECT_GT(sphere_pixels, 100);
  EXPECT_GT(box_pixels, 100);
}

TEST(DepthCamera, NoiseHasTheModelsSpreadAndDropsGrazingAndEdgePixels) {
  RayScene scene;
  const int table = scene.add_box(Eigen::Vector3d(20.0, 20.0, 0.1));
  scene.set_pose(table, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -0.05)));
  PinholeCamera c = small_camera(400, 250);  // 10^5 pixels
  c.look_at(Eigen::Vector3d(0.0, 0.0, 2.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  const DepthFrame ideal = capture_depth(scene, c);
  const DepthNoise noise;
  const DepthFrame noisy = with_noise(ideal, c, noise, 42);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < noisy.depth_m.size(); ++i) {
    if (!std::isfinite(noisy.depth_m[i])) continue;
    const double e = noisy.depth_m[i] - ideal.depth_m[i];
    sum += e;
    sum2 += e * e;
    ++n;
  }
  ASSERT_EQ(n, 100000) << "a level plane facing the camera loses no pixel";
  const double sigma = noise.sigma_m(2.0);
  EXPECT_NEAR(sum / n, 0.0, 0.1 * sigma);
  EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), sigma, 0.1 * sigma);
  EXPECT_EQ(with_noise(ideal, c, noise, 42).depth_m, noisy.depth_m) << "the same seed, the same frame";

  // Seen at 85 degrees of incidence the plane returns nothing; at 70 degrees everything.
  for (const double incidence_deg : {85.0, 70.0}) {
    const double a = incidence_deg * std::numbers::pi / 180.0;
    PinholeCamera g = small_camera(8, 6);
    g.intrinsics = PinholeIntrinsics::from_fov(8, 6, 0.01, 0.01);  // a narrow view: one incidence
    g.look_at(Eigen::Vector3d(0.0, -1.0 * std::sin(a), 1.0 * std::cos(a)), Eigen::Vector3d::Zero());
    const DepthFrame seen = with_noise(capture_depth(scene, g), g, noise, 1);
    int returns = 0;
    for (const double z : seen.depth_m) returns += std::isfinite(z) ? 1 : 0;
    EXPECT_EQ(returns, incidence_deg > 80.0 ? 0 : 48) << incidence_deg;
  }

  // A box on the plane: the pixels along its silhouette drop out, its top's inside returns.
  const int box = scene.add_box(Eigen::Vector3d(0.4, 0.4, 0.4));
  scene.set_pose(box, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.2)));
  const DepthFrame with_box = capture_depth(scene, c);
  const DepthFrame measured = with_noise(with_box, c, noise, 3);
  const int u0 = c.intrinsics.width / 2, v0 = c.intrinsics.height / 2;
  EXPECT_TRUE(std::isfinite(measured.depth_m[measured.index(u0, v0)]));
  int edge_drops = 0;
  for (int u = u0; u < c.intrinsics.width - 1; ++u) {
    const std::size_t i = with_box.index(u, v0);
    if (with_box.body[i] != with_box.body[i + 1]) {
      edge_drops += !std::isfinite(measured.depth_m[i]) && !std::isfinite(measured.depth_m[i + 1]) ? 1 : 0;
    }
  }
  EXPECT_EQ(edge_drops, 1) << "both sides of the box's right edge drop out";
}

/// Centre of the sphere fitted to `cloud` by linear least squares, |p|^2 = 2 p . x + (r^2 - |x|^2).
Eigen::Vector3d fitted_centre(const std::vector<Eigen::Vector3d>& cloud) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(cloud.size()), 4);
  Eigen::VectorXd b(static_cast<Eigen::Index>(cloud.size()));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    A.row(k) << 2.0 * cloud[i].transpose(), 1.0;
    b[k] = cloud[i].squaredNorm();
  }
  return A.colPivHouseholderQr().solve(b).head<3>();
}

// The ideal cloud's fit is asserted; the noisy one's error is printed (with 1.7 mm of range noise
// a one-sided cap leaves the centre along the view axis free to trade against the radius).
TEST(DepthCamera, ASpheresVisiblePointsFitItsCentreWithinAMillimetre) {
  RayScene scene;
  const Eigen::Vector3d centre(0.02, -0.01, 0.05);
  const int ball = scene.add_sphere(0.035);
  scene.set_pose(ball, Eigen::Isometry3d(Eigen::Translation3d(centre)));
  PinholeCamera c;  // the Azure Kinect defaults
  c.look_at(Eigen::Vector3d(0.3, -0.5, 0.5), centre);
  const DepthFrame ideal = capture_depth(scene, c);
  const std::vector<Eigen::Vector3d> cloud = segmented_points_W(ideal, c, ball);
  ASSERT_GT(cloud.size(), 1000u);
  EXPECT_LT((fitted_centre(cloud) - centre).norm(), 1e-3);
  const std::vector<Eigen::Vector3d> noisy = segmented_points_W(with_noise(ideal, c, DepthNoise{}, 9), c, ball);
  std::printf("[camera] sphere fit from %zu points: ideal %.2e m, noisy %.2e m off the centre\n", cloud.size(),
              (fitted_centre(cloud) - centre).norm(), (fitted_centre(noisy) - centre).norm());
}

}  // namespace
}  // namespace griplab::engine
