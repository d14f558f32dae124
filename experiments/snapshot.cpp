#include "experiments/snapshot.h"

#include "engine/camera/depth_frame.h"
#include "engine/grasp/pinch_pregrasp.h"
#include "engine/input_error.h"
#include "experiments/number_format.h"
#include "experiments/png_image.h"
#include "experiments/trace_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <limits>
#include <optional>
#include <span>
#include <string_view>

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
constexpr Colour kForce = {0.85, 0.10, 0.10};
constexpr double kForceBarWidth_m = 0.003;
constexpr double kLeastDrawnForce_N = 0.01;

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

/// Towards the light: from above and behind the camera.
Eigen::Vector3d light_direction_W(const engine::PinholeCamera& camera) {
  return -(camera.T_W_C.linear() * Eigen::Vector3d(0.3, -0.8, -1.0)).normalized();
}

/// The colour of a body in a picture.
Colour colour_of(engine::BodyRole role) {
  switch (role) {
    case engine::BodyRole::table: return kTable;
    case engine::BodyRole::target: return kObject;
    case engine::BodyRole::other_object: return kOtherObject;
    case engine::BodyRole::hand: return kHand;
  }
  return kHand;
}

/// Diffuse shading of a depth frame: each body's colour (by its role, `roles[ray body]`) times
/// (ambient + its light).
RgbImage shade(const engine::DepthFrame& f, const engine::PinholeCamera& camera,
               const std::vector<engine::BodyRole>& roles) {
  const Eigen::Vector3d light_W = light_direction_W(camera);
  RgbImage image(f.width, f.height);
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = f.index(u, v);
      const int b = f.body[i];
      Colour c = kSky;
      double light = 1.0;
      if (b != engine::RayScene::kNoBody) {
        c = colour_of(roles[static_cast<std::size_t>(b)]);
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

/// Each tactile sensor's force on the object as a bar from its centre of pressure (header), in
/// a scene of its own.
void add_force_bars(engine::RayScene& rays, const engine::Scene& scene, std::span<const engine::PadTotals> tactile) {
  for (std::size_t f = 0; f < tactile.size(); ++f) {
    const engine::PadTotals& t = tactile[f];
    const Eigen::Vector3d f_T(-t.shear_P.x(), -t.shear_P.y(), t.normal_N);
    if (f_T.norm() < kLeastDrawnForce_N) continue;
    const Eigen::Isometry3d T_W_T = scene.tactile_pose_W(static_cast<int>(f));
    const Eigen::Vector3d along_W = T_W_T.linear() * f_T.normalized();
    const double length_m = kForceBar_m_per_N * f_T.norm();
    Eigen::Isometry3d T_W_bar = Eigen::Isometry3d::Identity();
    T_W_bar.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), along_W).toRotationMatrix();
    T_W_bar.translation() = T_W_T * t.cop_P + 0.5 * length_m * along_W;
    engine::RayBodyGeometry g;
    g.add_box(T_W_bar, Eigen::Vector3d(kForceBarWidth_m, kForceBarWidth_m, length_m));
    rays.add_body(g);
  }
}

/// The force bars over `image`, seen through whatever hides them (inside the object or a
/// fingertip), lit as the scene is.
void overlay_force_bars(const engine::Scene& scene, std::span<const engine::PadTotals> tactile,
                        const engine::PinholeCamera& camera, RgbImage& image) {
  engine::RayScene bars;
  add_force_bars(bars, scene, tactile);
  if (bars.body_count() == 0) return;
  const engine::DepthFrame f = engine::capture_depth(bars, camera);
  const Eigen::Vector3d light_W = light_direction_W(camera);
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = f.index(u, v);
      if (f.body[i] == engine::RayScene::kNoBody) continue;
      const double light = 0.5 + 0.5 * std::abs(f.normal_W[i].dot(light_W));
      std::uint8_t* p = image.pixel(u, v);
      for (std::size_t k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(255.0 * kForce[k] * light));
    }
  }
}

/// A pinch sample's pad readings as the hand's (no centre of pressure: the pad centre).
std::vector<engine::PadTotals> pad_readings(const TraceSample& s) {
  std::vector<engine::PadTotals> pads(2);
  for (std::size_t p = 0; p < 2; ++p) {
    pads[p].normal_N = s.pad_normal_N[p];
    pads[p].shear_P = s.pad_shear_P[p];
  }
  return pads;
}

/// Draws one trial's scene at chosen samples from a camera aimed at where the object was at
/// the first sample.
class SceneDrawer {
 public:
  explicit SceneDrawer(const SnapshotOptions& options) : options_(options) {}

  /// Aims the camera at the first scene it is given.
  void aim(const engine::Scene& scene) {
    if (!camera_) camera_ = snapshot_camera(scene.object_state().T_W_B.translation());
  }
  void draw(const engine::Scene& scene, std::span<const engine::PadTotals> tactile, double t_s, const fs::path& file,
            SnapshotResult& r) {
    aim(scene);
    engine::RayScene rays;
    std::vector<engine::BodyRole> roles;
    for (const engine::BodySurface& b : scene.body_surfaces()) {
      if (b.surface_B.empty()) continue;
      rays.set_pose(rays.add_body(b.surface_B), b.T_W_B);
      roles.push_back(b.role);
    }
    const engine::DepthFrame frame = engine::capture_depth(rays, *camera_);
    RgbImage image = shade(frame, *camera_, roles);
    if (options_.forces) overlay_force_bars(scene, tactile, *camera_, image);
    write_png(image, file);
    r.images.push_back(file);
    r.taken_at_s.push_back(t_s);
  }

 private:
  SnapshotOptions options_;
  std::optional<engine::PinholeCamera> camera_;
};

/// Refuses what write_snapshots refuses before any run, and makes `dir`.
void check_snapshot_trial(const Experiment& experiment, std::uint64_t trial, const fs::path& dir) {
  check_trace_trial(experiment, trial);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw InputError(dir.string() + ": cannot create the directory: " + error.message());
}

/// A depth frame as a picture (header): grey by depth, the object orange, no return black.
RgbImage depth_picture(const engine::DepthFrame& f, int object_ray_body) {
  double near_m = std::numeric_limits<double>::infinity(), far_m = -near_m;
  for (const double z : f.depth_m) {
    if (std::isnan(z)) continue;
    near_m = std::min(near_m, z);
    far_m = std::max(far_m, z);
  }
  const double span_m = std::max(far_m - near_m, 1e-3);
  RgbImage image(f.width, f.height);
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = f.index(u, v);
      const double z = f.depth_m[i];
      const double grey = std::isnan(z) ? 0.0 : 0.25 + 0.75 * (z - near_m) / span_m;
      Colour c = {grey, grey, grey};
      if (!std::isnan(z) && f.body[i] == object_ray_body) c = kObject;
      std::uint8_t* px = image.pixel(u, v);
      for (std::size_t k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(std::lround(255.0 * c[k]));
    }
  }
  return image;
}

/// What the prediction's camera saw (header), or nothing for another grasp source.
void write_camera_view(const Experiment& experiment, std::uint64_t trial, const fs::path& file, SnapshotResult& r) {
  const ResolvedTrial resolved = experiment.resolve(trial);
  if (resolved.inputs.grasp_source != engine::GraspSource::prediction) return;
  engine::GraspPredictionSettings settings = resolved.inputs.prediction;
  settings.keep_frame = true;
  const std::uint64_t seed = camera_noise_seed(resolved.inputs.seed);
  if (resolved.hand_model) {
    const HandTrialInputs in = hand_trial_inputs(resolved);
    const engine::HandPregrasp p = engine::predict_hand_pregrasp(in.scene, settings, false, seed);
    write_png(depth_picture(*p.frame, p.object_ray_body), file);
  } else {
    const engine::PinchPregraspResult p = engine::predict_pinch_pregrasp(resolved.inputs.scene, settings, false, seed);
    write_png(depth_picture(*p.frame, p.object_ray_body), file);
  }
  r.images.push_back(file);
  r.taken_at_s.push_back(std::numeric_limits<double>::quiet_NaN());
}

/// Runs `trial` again and calls `draw(scene, tactile readings, t_s, phase)` for each sample,
/// whichever hand it has.
template <class Draw>
TrialRow run_drawing(const Experiment& experiment, std::uint64_t trial, Draw draw) {
  const auto on_pinch = [&](const TraceSample& s) {
    if (s.scene != nullptr) draw(*s.scene, pad_readings(s), s.t_s, s.phase);
  };
  const auto on_hand = [&](const HandTraceSample& s) {
    if (s.scene != nullptr) draw(*s.scene, s.tactile, s.t_s, s.phase);
  };
  return experiment.run_traced(trial, on_pinch, on_hand);
}

}  // namespace

SnapshotResult write_snapshots(const Experiment& experiment, std::uint64_t trial, const std::vector<double>& at_s,
                               const fs::path& dir, const SnapshotOptions& options) {
  check_times(at_s);
  check_snapshot_trial(experiment, trial, dir);
  SnapshotResult r;
  SceneDrawer drawer(options);
  std::size_t next = 0;
  r.row = run_drawing(experiment, trial, [&](const engine::Scene& scene, std::span<const engine::PadTotals> tactile,
                                             double t_s, const char*) {
    drawer.aim(scene);
    if (next >= at_s.size() || t_s + 1e-9 < at_s[next]) return;
    drawer.draw(scene, tactile, t_s, dir / ("trial-" + std::to_string(trial) + "-t" + format_number(at_s[next]) + ".png"), r);
    ++next;
  });
  return r;
}

SnapshotResult write_stage_snapshots(const Experiment& experiment, std::uint64_t trial, const fs::path& dir,
                                     const SnapshotOptions& options) {
  check_snapshot_trial(experiment, trial, dir);
  SnapshotResult r;
  const std::string stem = "trial-" + std::to_string(trial) + "-";
  write_camera_view(experiment, trial, dir / (stem + "camera.png"), r);
  SceneDrawer drawer(options);
  constexpr std::array<std::pair<const char*, const char*>, 4> kStages = {
      {{"", "pregrasp"}, {"lift", "lift"}, {"hold", "hold"}, {"done", "end"}}};
  std::size_t next = 0;
  r.row = run_drawing(experiment, trial, [&](const engine::Scene& scene, std::span<const engine::PadTotals> tactile,
                                             double t_s, const char* phase) {
    // The first sample is the pre-grasp; later stages at their phase's first sample, skipping
    // stages a trial never reaches (one that ends before the lift still gets its end).
    for (std::size_t k = next; k < kStages.size(); ++k) {
      if (k > 0 && std::string_view(phase) != kStages[k].first) continue;
      drawer.draw(scene, tactile, t_s, dir / (stem + kStages[k].second + ".png"), r);
      next = k + 1;
      return;
    }
  });
  return r;
}

}  // namespace griplab::experiments
