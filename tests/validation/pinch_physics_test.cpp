// SPEC §7: the pinch against closed-form answers. Scenes are built inline on the engine API.

#include "engine/pinch_scene.h"
#include "engine/tactile_pad.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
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
    scene.tactile_contacts(p, contacts);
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
  /// Called after every step of the hold.
  std::function<void(const PinchScene&)> during_hold;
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
    if (k >= 300 + lift_steps && run.during_hold) run.during_hold(scene);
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

// The 24 mm pad lies inside the cube's 50 mm face: its contact polygon is the pad itself, four
// points at its corners, one in each corner taxel of the 3 x 3 grid, summing to the grip. How
// the grip splits over the four corners is statically indeterminate between rigid bodies;
// the solver's split puts the centre of pressure near the pad's centre (measured: 0.8 mm).
TEST(PadContacts, FlatFaceFillsTheCornerTaxelsAroundACentredPressure) {
  PinchScene scene(cube_scene(0.1, 0.5));
  PinchRun run;
  run.grip_N = 2.0;
  run.hold_s = 0.5;
  (void)run_pinch(scene, run);
  for (int pad = 0; pad < 2; ++pad) {
    SCOPED_TRACE(testing::Message() << "pad " << pad);
    std::vector<TactileContact> contacts;
    scene.tactile_contacts(pad, contacts);
    ASSERT_EQ(contacts.size(), 4u);
    std::vector<int> taxels;
    for (const TactileContact& c : contacts) {
      taxels.push_back(c.taxel);
      EXPECT_NEAR(std::abs(c.p_P.x()), 0.012, 1e-4);
      EXPECT_NEAR(std::abs(c.p_P.y()), 0.012, 1e-4);
    }
    std::sort(taxels.begin(), taxels.end());
    EXPECT_EQ(taxels, (std::vector<int>{0, 2, 6, 8}));
    const PadTotals t = pad_totals(contacts);
    EXPECT_NEAR(t.normal_N, run.grip_N, kForceTolerance * run.grip_N);
    EXPECT_LT(t.cop_P.head<2>().norm(), 2e-3);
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
  (void)run_pinch(scene, run);
  const Eigen::Vector3d p_object = scene.object_state().T_W_B.translation();
  const Eigen::Vector3d p_hand = scene.hand_pose_W().translation();
  return (p_object - p_hand).norm() < 0.01 && read_pads(scene).pad[0].normal_N > 0.05;
}

// SPEC §3.2, README "Contacts": the cone holds a 45 degree load exactly at the Coulomb grip
// |(mg, mg)| / (2 mu). Bullet's box clamp, aligned with the hand's y and z axes, allows up to
// sqrt(2) times that: it holds at 80 % of the Coulomb grip, where Coulomb says it slips. (Below
// 74 % the lift itself, which needs 1.05 of the axis capacity, would decide the outcome.)
TEST(DiagonalPull, ConeHoldsAtTheCoulombGripBoxBeyondIt) {
  EXPECT_TRUE(holds_diagonal_load(FrictionModel::cone, 1.02));
  EXPECT_FALSE(holds_diagonal_load(FrictionModel::cone, 0.98));
  EXPECT_TRUE(holds_diagonal_load(FrictionModel::box, 0.80));  // Coulomb: slips
}

// README "Contacts": a held object's pads carry no tangential force its load does not
// require. At 1.02 x the Coulomb grip, through a 3 s hold: each pad's shear within mu N at
// every step, and no sideways couple between the pads. The systematic couple of a fixed row
// order (15 % of m g and growing, README) is gone; what remains is zero-mean solver noise of
// the indeterminate couple: its mean over the hold is below 1 % of m g, and no step exceeds
// 3 % (measured: 2.4 % and 1.4 % at most for the two cubes).
TEST(HeldCube, PadsCarryOnlyTheLoad) {
  // The pad frame is fixed to the finger; a contact normal tilted from it by theta moves
  // theta N between the pad's normal and shear readings: 1e-4 allows theta < 3e-5 rad.
  constexpr double kPadFrameTilt = 1e-4;
  constexpr double kMeanCouple = 0.01;  // of m g
  constexpr double kPeakCouple = 0.03;  // of m g
  for (const auto& [mass, mu] : {std::pair{0.05, 0.3}, std::pair{0.2, 1.0}}) {
    SCOPED_TRACE(testing::Message() << "m = " << mass << " kg, mu = " << mu);
    PinchScene scene(cube_scene(mass, mu));
    const double mg = mass * kG;
    PinchRun run;
    run.grip_N = 1.02 * mg / (2.0 * mu);
    run.hold_s = 3.0;
    double worst_cone = 0.0;      // max over steps and pads of |shear| / (mu N)
    double worst_sideways = 0.0;  // max over steps and pads of |shear along x_P|
    double sideways_sum = 0.0;
    long samples = 0;
    run.during_hold = [&](const PinchScene& s) {
      const Totals t = read_pads(s);
      for (const PadTotals& pad : t.pad) {
        worst_cone = std::max(worst_cone, pad.shear_P.norm() / (mu * pad.normal_N));
        worst_sideways = std::max(worst_sideways, std::abs(pad.shear_P.x()));
        sideways_sum += std::abs(pad.shear_P.x());
        ++samples;
      }
    };
    (void)run_pinch(scene, run);
    EXPECT_LE(worst_cone, 1.0 + kPadFrameTilt);
    EXPECT_LT(sideways_sum / static_cast<double>(samples), kMeanCouple * mg);
    EXPECT_LT(worst_sideways, kPeakCouple * mg);
    // Held: the cube rose with the hand.
    EXPECT_GT(scene.object_state().T_W_B.translation().z(), 0.025 + 0.049);
  }
}

/// A scene with gravity too weak to matter (1e-4 g): loads on the object are what the test
/// applies, and the table carries no friction.
SceneSpec weightless_cube(double mass_kg, double mu) {
  SceneSpec s = cube_scene(mass_kg, mu);
  s.world.gravity_z_m_s2 = -1e-3;
  return s;
}

/// Closes the fingers on the object with `grip_N` and squeezes for 0.3 s.
void close_and_squeeze(PinchScene& scene, double grip_N) {
  const Eigen::Isometry3d T0 = scene.initial_hand_pose_W();
  for (int k = 0; k < 3000; ++k) {
    scene.set_hand_target(T0);
    scene.command_fingers({FingerMode::close, grip_N});
    scene.step();
    const Totals t = read_pads(scene);
    if (t.pad[0].normal_N > 0.05 && t.pad[1].normal_N > 0.05) break;
  }
  for (int k = 0; k < 300; ++k) {
    scene.set_hand_target(T0);
    scene.command_fingers({FingerMode::force, grip_N});
    scene.step();
  }
}

/// Orientation of the object in pad 0's frame.
Eigen::Matrix3d R_pad_object(const PinchScene& scene) {
  return scene.tactile_pose_W(0).linear().transpose() * scene.object_state().T_W_B.linear();
}

/// Rotation of the object on the pads about the pinch axis (pad 0's normal) since `R0`, an
/// earlier R_pad_object [rad]: the twist slip, apart from the hand's own compliance.
double twist_on_pads(const PinchScene& scene, const Eigen::Matrix3d& R0) {
  const Eigen::AngleAxisd d(R_pad_object(scene) * R0.transpose());
  return d.angle() * d.axis().z();
}

// README "Contacts": a flat face twisted in the pinch breaks away at the torque of its contact
// patch, 2 pads x mu N x r, r the mean distance from the centre over the patch (uniform
// pressure). The 24 mm square pad lies inside the 50 mm cube's face: r = 0.38260 x 24 mm.
// Bullet's four corner points, each in its own cone, would hold 0.707 x 24 mm instead, and a
// spinning row on top of them more. The cube is lifted 10 mm off the table first, so the
// table takes none of the torque.
TEST(FlatTwist, BreaksAwayAtThePatchTorque) {
  const double mu = 0.5;
  const double grip_N = 1.0;
  PinchScene scene(weightless_cube(0.1, mu));
  close_and_squeeze(scene, grip_N);
  const Eigen::Isometry3d T0 = scene.initial_hand_pose_W();
  const auto hold_at = [&](double lift_m, double torque_Nm) {
    Eigen::Isometry3d T = T0;
    T.translation().z() += lift_m;
    scene.set_hand_target(T);
    scene.command_fingers({FingerMode::force, grip_N});
    scene.apply_object_torque(torque_Nm * scene.hand_pose_W().linear().col(0));
    scene.step();
  };
  for (int k = 1; k <= 300; ++k) hold_at(0.01 * k / 300.0, 0.0);
  const double side = 0.024;
  const double arm = (std::sqrt(2.0) + std::asinh(1.0)) / 6.0 * side;
  const double expected_Nm = 2.0 * mu * grip_N * arm;
  const Eigen::Matrix3d R0 = R_pad_object(scene);
  constexpr double kBreakAway_rad = 1e-3;  // 12 um at the pad's corners
  const long steps = std::lround(4.0 / scene.time_step_s());  // 0 -> 1.2 x expected in 4 s
  double breakaway_Nm = -1.0;
  for (long k = 0; k < steps && breakaway_Nm < 0.0; ++k) {
    const double torque = 1.2 * expected_Nm * static_cast<double>(k) / static_cast<double>(steps);
    hold_at(0.01, torque);
    if (std::abs(twist_on_pads(scene, R0)) > kBreakAway_rad) breakaway_Nm = torque;
  }
  ASSERT_GT(breakaway_Nm, 0.0) << "never broke away up to 1.2 x the patch torque";
  std::cout << "[twist] break-away " << breakaway_Nm << " N m, patch " << expected_Nm << " N m\n";
  EXPECT_NEAR(breakaway_Nm, expected_Nm, 0.05 * expected_Nm);
}

// Kinetic friction: a cube pulled between the pads along the pad plane with a constant force
// F > 2 mu_k N accelerates at a = (F - 2 mu_k N) / m; released, it decelerates at
// 2 mu_k N / m, stops, and static friction holds it.
TEST(KineticFriction, SlidingBlockAcceleratesAtTheClosedFormRate) {
  const double mass = 0.5;
  const double mu = 0.6;
  const double mu_k = 0.4;
  const double grip_N = 1.0;
  SceneSpec spec = weightless_cube(mass, mu);
  spec.object.mu_kinetic = mu_k;
  PinchScene scene(spec);
  close_and_squeeze(scene, grip_N);
  const double dt = scene.time_step_s();
  // 10 % beyond the static limit 2 mu N: a = 1.04 m/s^2, so the cube slides a few mm in
  // the 0.1 s measured and stays well inside the pads.
  const double pull_N = 1.1 * 2.0 * mu * grip_N;
  const Eigen::Vector3d up_W = scene.hand_pose_W().linear().col(2);
  const auto speed = [&] { return scene.object_state().v_W.dot(up_W); };
  const auto step = [&](double f) {
    scene.set_hand_target(scene.initial_hand_pose_W());
    scene.command_fingers({FingerMode::force, grip_N});
    scene.apply_object_force(f * up_W);
    scene.step();
  };
  for (int k = 0; k < 20; ++k) step(pull_N);  // breaks loose and starts sliding
  const double v0 = speed();
  for (int k = 0; k < 100; ++k) step(pull_N);
  const double a_pull = (speed() - v0) / (100 * dt);
  const double expected_pull = (pull_N - 2.0 * mu_k * grip_N) / mass;
  EXPECT_NEAR(a_pull, expected_pull, 0.02 * expected_pull);
  const double v1 = speed();
  for (int k = 0; k < 40; ++k) step(0.0);
  const double a_free = (speed() - v1) / (40 * dt);
  const double expected_free = -2.0 * mu_k * grip_N / mass;
  EXPECT_NEAR(a_free, expected_free, 0.02 * std::abs(expected_free));
  for (int k = 0; k < 1000; ++k) step(0.0);  // stopped: static friction holds it at rest
  EXPECT_LT(std::abs(speed()), 1e-4);
  EXPECT_GT(read_pads(scene).pad[0].normal_N, 0.9 * grip_N);  // still in the grasp
}

// The tared wrist load during a known arm acceleration a: the object's weight and inertia
// plus the hand's own inertia, m_obj (g + a) + m_hand a (SPEC §3; README "Slip prevention").
TEST(WristLoad, CarriesTheHandsInertiaDuringAnArmAcceleration) {
  const double mass = 0.1;
  const double mu = 0.5;
  SceneSpec spec = cube_scene(mass, mu);
  PinchScene scene(spec);
  const double grip_N = 3.0 * mass * kG / (2.0 * mu);
  const Eigen::Isometry3d T0 = scene.initial_hand_pose_W();
  for (int k = 0; k < 200; ++k) {
    scene.set_hand_target(T0);
    scene.command_fingers({FingerMode::open, 0.0});
    scene.step();
  }
  const Wrench tare = scene.wrist_wrench();
  close_and_squeeze(scene, grip_N);
  // A slow lift off the table, then a constant upward acceleration.
  const double dt = scene.time_step_s();
  Eigen::Isometry3d T = T0;
  for (int k = 0; k < 500; ++k) {
    T.translation().z() = T0.translation().z() + 0.02 * 0.5 * (1.0 - std::cos(M_PI * k / 500.0));
    scene.set_hand_target(T);
    scene.command_fingers({FingerMode::force, grip_N});
    scene.step();
  }
  const double z1 = T.translation().z();
  const double a = 2.0;  // m/s^2
  double load_N = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double t = k * dt;
    T.translation().z() = z1 + 0.5 * a * t * t;
    scene.set_hand_target(T);
    scene.command_fingers({FingerMode::force, grip_N});
    scene.step();
    load_N = -(scene.wrist_wrench().f_S.z() - tare.f_S.z());
  }
  const HandSpec& h = spec.hand;
  const double hand_kg = h.palm_mass_kg + 2.0 * h.finger_mass_kg;
  const double expected = mass * (kG + a) + hand_kg * a;
  EXPECT_NEAR(load_N, expected, 0.01 * expected);
}

}  // namespace
}  // namespace griplab::engine
