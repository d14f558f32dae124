// SPEC §7: the pinch against closed-form answers. Scenes are built inline on the engine API.

#include "engine/pinch_scene.h"
#include "engine/tactile_pad.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace griplab::engine {
namespace {

constexpr double kG = 9.81;
constexpr double kForceTolerance = 0.02;  // SPEC §7: within 2 %
constexpr double kDriftTolerance_m = 1e-4;  // issue: under 0.1 mm in 10 s

struct Totals {
  PadTotals pad[2];
  [[nodiscard]] double normal_sum() const { return pad[0].normal_N + pad[1].normal_N; }
  [[nodiscard]] double shear_y_sum() const { return pad[0].shear_P.y() + pad[1].shear_P.y(); }
};

Totals read_pads(const PinchScene& scene) {
  Totals t;
  std::vector<TactileContact> contacts;
  for (int p = 0; p < 2; ++p) {
    scene.pad_contacts(p, contacts);
    t.pad[p] = pad_totals(contacts);
  }
  return t;
}

/// Closes on the object with `grip_N`, squeezes, lifts `lift_m` in `lift_s`, holds `hold_s`.
/// `pull_W(t)` is applied to the object from the start of the hold. Returns the tared wrist
/// wrench at the end and leaves the scene in its final state.
struct PinchRun {
  double grip_N = 1.0;
  double lift_m = 0.05;
  double lift_s = 2.0;
  double hold_s = 2.0;
  Eigen::Vector3d pull_W = Eigen::Vector3d::Zero();
};

Wrench run_pinch(PinchScene& scene, const PinchRun& run) {
  const Eigen::Isometry3d T0 = scene.initial_hand_pose_W();
  const double dt = scene.time_step_s();
  Wrench tare;
  for (int k = 0; k < 200; ++k) {  // settle open
    scene.set_hand_target(T0);
    scene.command_fingers({FingerMode::open, 0.0});
    scene.step();
  }
  tare = scene.wrist_wrench();
  for (int k = 0; k < 3000; ++k) {  // close
    scene.set_hand_target(T0);
    scene.command_fingers({FingerMode::close, run.grip_N});
    scene.step();
    const Totals t = read_pads(scene);
    if (t.pad[0].normal_N > 0.05 && t.pad[1].normal_N > 0.05) break;
  }
  const long lift_steps = std::lround(run.lift_s / dt);
  const long hold_steps = std::lround(run.hold_s / dt);
  for (long k = 0; k < 300 + lift_steps + hold_steps; ++k) {
    Eigen::Isometry3d T = T0;
    const double s = std::clamp(static_cast<double>(k - 300) / static_cast<double>(lift_steps), 0.0, 1.0);
    T.translation().z() += run.lift_m * 0.5 * (1.0 - std::cos(std::numbers::pi * s));
    scene.set_hand_target(T);
    scene.command_fingers({FingerMode::force, run.grip_N});
    if (k >= 300 + lift_steps) {  // the pull ramps up over the first half second of the hold
      const double ramp = std::min(1.0, static_cast<double>(k - 300 - lift_steps) * dt / 0.5);
      scene.apply_object_force(ramp * run.pull_W);
    }
    scene.step();
  }
  Wrench w = scene.wrist_wrench();
  w.f_S -= tare.f_S;
  w.tau_S -= tare.tau_S;
  return w;
}

SceneSpec cube_scene(double mass_kg, double mu) {
  SceneSpec s;
  s.object.shape = ShapeKind::box;
  s.object.size_m = Eigen::Vector3d(0.05, 0.05, 0.05);
  s.object.mass_kg = mass_kg;
  s.object.mu = mu;
  return s;
}

TEST(StaticHold, TactileAndWristForcesMatchGripAndWeight) {
  for (const auto& [mass, mu] : {std::pair{0.1, 0.5}, std::pair{0.3, 0.8}, std::pair{0.05, 0.3}}) {
    PinchScene scene(cube_scene(mass, mu));
    PinchRun run;
    run.grip_N = 2.0 * mass * kG / (2.0 * mu);
    const Wrench w = run_pinch(scene, run);
    const Totals t = read_pads(scene);
    const double mg = mass * kG;
    SCOPED_TRACE(testing::Message() << "m = " << mass << " kg, mu = " << mu);
    // Each pad's normal force is the grip; their sum is twice it.
    EXPECT_NEAR(t.pad[0].normal_N, run.grip_N, kForceTolerance * run.grip_N);
    EXPECT_NEAR(t.pad[1].normal_N, run.grip_N, kForceTolerance * run.grip_N);
    // The object drags both pads down: the summed shear along y_P (up) is -m g.
    EXPECT_NEAR(-t.shear_y_sum(), mg, kForceTolerance * mg);
    // The tared load cell carries the object's weight (hand frame z up: force on arm is -m g).
    EXPECT_NEAR(-w.f_S.z(), mg, kForceTolerance * mg);
    EXPECT_LT(scene.table_normal_force_N(), 1e-9);  // lifted off
    EXPECT_GT(scene.object_state().T_W_B.translation().z(), 0.025 + 0.045);
  }
}

TEST(TableRest, ObjectDoesNotDrift) {
  PinchScene scene(cube_scene(0.2, 0.5));
  const Eigen::Vector3d p0 = scene.object_state().T_W_B.translation();
  for (int k = 0; k < 10000; ++k) {  // 10 s, hand open above
    scene.set_hand_target(scene.initial_hand_pose_W());
    scene.command_fingers({FingerMode::open, 0.0});
    scene.step();
  }
  const Eigen::Vector3d drift = scene.object_state().T_W_B.translation() - p0;
  EXPECT_LT(drift.norm(), kDriftTolerance_m) << "drift " << drift.transpose();
  EXPECT_NEAR(scene.table_normal_force_N(), 0.2 * kG, kForceTolerance * 0.2 * kG);
}

/// Holds the cube with a grip giving a tangential capacity of `capacity_factor` times the
/// demand of weight plus a horizontal pull of equal size (a 45 degree diagonal load).
bool holds_diagonal_load(FrictionModel model, double capacity_factor) {
  const double mass = 0.1;
  const double mu = 0.5;
  SceneSpec spec = cube_scene(mass, mu);
  spec.world.friction_model = model;
  PinchScene scene(spec);
  const double mg = mass * kG;
  const double demand = std::sqrt(2.0) * mg;  // |(0, mg, mg)|
  PinchRun run;
  run.grip_N = capacity_factor * demand / (2.0 * mu);
  run.grip_N = std::max(run.grip_N, 1.05 * mg / (2.0 * mu));  // the lift itself must hold
  run.hold_s = 2.0;
  run.pull_W = Eigen::Vector3d(0.0, mg, 0.0);
  const Eigen::Vector3d p0 = [&] {
    (void)run_pinch(scene, run);
    return scene.object_state().T_W_B.translation();
  }();
  const Eigen::Vector3d p_hand = scene.hand_pose_W().translation();
  return (p0 - p_hand).norm() < 0.01 && read_pads(scene).pad[0].normal_N > 0.05;
}

// README "Friction": Bullet's clamp is a box aligned with the hand's y and z axes, so a 45
// degree load can be held with as little as 1/sqrt(2) = 71 % of the Coulomb grip; the cone
// projection enforces |f_t| <= mu f_n. (Below 74 % the lift itself, which needs 1.05 of the
// axis capacity, would decide the outcome, so 80 % is the probe.)
TEST(DiagonalPull, BoxHoldsBeyondCoulombConeDoesNot) {
  EXPECT_TRUE(holds_diagonal_load(FrictionModel::box, 0.80));   // Coulomb says: slips
  EXPECT_FALSE(holds_diagonal_load(FrictionModel::cone, 0.80));
}

}  // namespace
}  // namespace griplab::engine
