#include "experiments/snapshot.h"

#include "engine/camera/depth_frame.h"
#include "engine/camera/world_mirror.h"
#include "engine/input_error.h"
#include "experiments/number_format.h"
#include "experiments/png_image.h"
#include "experiments/trace_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 800;
constexpr int kHeight = 600;
constexpr double kFieldOfView_rad = 50.0 * std::numbers::pi / 180.0;

using Colour = std::array<double, 3>;
constexpr Colour kSky = {0.93, 0.95, 0.98};
constexpr Colour kTable = {0.82, 0.80, 0.76};
constexpr Colour kObject = {0.95, 0.55, 0.15};
constexpr Colour kOtherObject = {0.30, 0.50, 0.85};
constexpr Colour kHand = {0.35, 0.36, 0.40};

void check_times(const std::vector<double>& at_s) {
  if (at_s.empty()) throw InputError("--at: give at least one time, e.g. --at 1.0,3.5");
  for (std::size_t i = 0; i < at_s.size(); ++i) {
    if (!std::isfinite(at_s[i]) || at_s[i] < 0.0 || (i > 0 && at_s[i] <= at_s[i - 1])) {
      throw InputError("--at " + format_number(at_s[i]) + ": times must be finite, >= 0 and increasing [s]");
    }
  }
}

engine::PinholeCamera snapshot_camera(const Eigen::Vector3d& target_W) {
  engine::PinholeCamera c;
  const double vertical_rad = 2.0 * std::atan(std::tan(0.5 * kFieldOfView_rad) * kHeight / kWidth);
  c.intrinsics = engine::PinholeIntrinsics::from_fov(kWidth, kHeight, kFieldOfView_rad, vertical_rad);
  c.near_m = 0.05;
  c.far_m = 10.0;
  const Eigen::Vector3d aim_W = target_W + Eigen::Vector3d(0.0, 0.0, 0.04);  // between object and palm
  c.look_at(aim_W + Eigen::Vector3d(0.26, -0.34, 0.22), aim_W);
  return c;
}

/// Diffuse shading of a depth frame: each body's colour times (ambient + its light).
RgbImage shade(const engine::DepthFrame& f, const engine::PinholeCamera& camera, const engine::WorldMirror& mirror,
               const engine::HandScene& scene) {
  const Eigen::Vector3d light_W = (camera.T_W_C.linear() * Eigen::Vector3d(0.3, -0.8, -1.0)).normalized() * -1.0;
  const int object = mirror.ray_body_of(scene.object_body());
  const int table = mirror.ray_body_of(scene.world().table());
  std::vector<int> others;
  for (int i = 0; i < scene.other_object_count(); ++i) others.push_back(mirror.ray_body_of(scene.other_body(i)));
  RgbImage image(f.width, f.height);
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = f.index(u, v);
      const int b = f.body[i];
      Colour c = kSky;
      double light = 1.0;
      if (b != engine::RayScene::kNoBody) {
        c = b == object ? kObject : b == table ? kTable
            : std::find(others.begin(), others.end(), b) != others.end() ? kOtherObject : kHand;
        light = 0.3 + 0.7 * std::abs(f.normal_W[i].dot(light_W));
      }
      std::uint8_t* p = image.pixel(u, v);
      for (std::size_t k = 0; k < 3; ++k) {
        p[k] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(c[k] * light, 0.0, 1.0)));
      }
    }
  }
  return image;
}

}  // namespace

SnapshotResult write_snapshots(const Experiment& experiment, std::uint64_t trial, const std::vector<double>& at_s,
                               const fs::path& dir) {
  check_trace_trial(experiment, trial);
  check_times(at_s);
  if (!experiment.resolve(trial).hand_model) {
    throw InputError("snapshot: trial " + std::to_string(trial) +
                     " uses the pinch gripper; snapshots are drawn for articulated hands (hand.card = leap_hand)");
  }
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw InputError(dir.string() + ": cannot create the directory: " + error.message());
  SnapshotResult r;
  std::unique_ptr<engine::WorldMirror> mirror;
  std::optional<engine::PinholeCamera> camera;
  std::size_t next = 0;
  const auto observe = [&](const HandTraceSample& s) {
    if (s.scene == nullptr) return;
    if (!mirror) {  // at the first sample: the camera aims at where the object starts
      mirror = std::make_unique<engine::WorldMirror>(s.scene->world());
      camera = snapshot_camera(s.scene->object_state().T_W_B.translation());
    }
    if (next >= at_s.size() || s.t_s + 1e-9 < at_s[next]) return;
    mirror->update();
    const engine::DepthFrame frame = engine::capture_depth(mirror->scene(), *camera);
    const fs::path file = dir / ("trial-" + std::to_string(trial) + "-t" + format_number(at_s[next]) + ".png");
    write_png(shade(frame, *camera, *mirror, *s.scene), file);
    r.images.push_back(file);
    r.taken_at_s.push_back(s.t_s);
    ++next;
  };
  r.row = experiment.run_traced(trial, {}, observe);
  return r;
}

}  // namespace griplab::experiments
