#include "experiments/pinch_trial.h"

#include "engine/input_error.h"
#include "engine/random.h"
#include "engine/tactile_pad.h"
#include "engine/wrist_load_cell.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace griplab::experiments {
namespace {

enum class Phase { settle, close, squeeze, lift, hold, done };

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::settle: return "settle";
    case Phase::close: return "close";
    case Phase::squeeze: return "squeeze";
    case Phase::lift: return "lift";
    case Phase::hold: return "hold";
    case Phase::done: return "done";
  }
  return "";
}

/// Steps per sample of a channel at `rate_Hz`, at least one.
long steps_per_sample(double rate_Hz, double dt) {
  return std::max(1L, std::lround(1.0 / (rate_Hz * dt)));
}

/// Smooth 0 -> 1 over [0, 1] with zero velocity at both ends.
double cosine_blend(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return 0.5 * (1.0 - std::cos(std::numbers::pi * s));
}

}  // namespace

std::vector<std::string> SensorSuite::validate() const {
  std::vector<std::string> problems = wrist_force.validate("sensors.wrist");
  for (auto& p : wrist_torque.validate("sensors.wrist_torque")) problems.push_back(p);
  for (auto& p : tactile.validate("sensors.tactile")) problems.push_back(p);
  return problems;
}

engine::TrialMetrics run_pinch_trial(const TrialInputs& in, policies::GripPolicy& policy,
                                     policies::GripForceController& controller,
                                     const TraceSink& trace) {
  std::vector<std::string> problems = in.protocol.validate();
  for (auto& p : in.sensors.validate()) problems.push_back(p);
  if (!problems.empty()) {
    std::ostringstream os;
    for (std::size_t i = 0; i < problems.size(); ++i) os << (i ? "; " : "") << problems[i];
    throw InputError(os.str());
  }
  engine::PinchScene scene(in.scene);
  engine::Rng rng(in.seed);
  policy.reset();
  controller.reset();

  const TrialProtocol& pr = in.protocol;
  const double dt = scene.time_step_s();
  const long tactile_every = steps_per_sample(in.sensors.tactile.rate_Hz, dt);
  const long wrist_every = steps_per_sample(in.sensors.wrist_force.rate_Hz, dt);
  const long policy_every = steps_per_sample(1.0 / policy.period_s(), dt);
  const long controller_every = steps_per_sample(1.0 / controller.period_s(), dt);
  const long trace_every = steps_per_sample(pr.trace_rate_Hz, dt);

  const Eigen::Isometry3d T_W_H0 = scene.initial_hand_pose_W();
  const double z0_object = scene.object_state().T_W_B.translation().z();

  engine::TrialMetrics m;
  std::vector<engine::TactileContact> contacts;
  engine::PadTotals ideal_pad[2];
  engine::PadTotals measured_pad[2];
  engine::Wrench tare;
  engine::WristReading wrist;
  double desired_grip = 0.0;
  double actuator = 0.0;
  bool policy_started = false;
  bool have_lift_reference = false;
  Eigen::Vector3d p_lift_H = Eigen::Vector3d::Zero();
  double slip_m = 0.0;

  Phase phase = Phase::settle;
  double phase_start_s = 0.0;
  const auto enter = [&](Phase next) {
    phase = next;
    phase_start_s = scene.time_s();
  };

  for (long k = 0; phase != Phase::done; ++k) {
    const double t = scene.time_s();
    const double in_phase = t - phase_start_s;

    // Phase transitions (decided on the state after the previous step).
    switch (phase) {
      case Phase::settle:
        if (in_phase >= pr.settle_s) enter(Phase::close);
        break;
      case Phase::close:
        if (ideal_pad[0].normal_N > pr.contact_threshold_N &&
            ideal_pad[1].normal_N > pr.contact_threshold_N) {
          enter(Phase::squeeze);
        } else if (in_phase >= pr.close_timeout_s) {
          m.invalid_reason = "the fingers did not reach the object within protocol.close_timeout_s";
          enter(Phase::done);
        }
        break;
      case Phase::squeeze:
        if (in_phase >= pr.squeeze_s) enter(Phase::lift);
        break;
      case Phase::lift:
        if (in_phase >= pr.lift_s) enter(Phase::hold);
        break;
      case Phase::hold:
        if (in_phase >= pr.hold_s) enter(Phase::done);
        break;
      case Phase::done: break;
    }
    if (phase == Phase::done) break;

    // Sensors, at their own rates (sample and hold).
    if (k % tactile_every == 0) {
      for (int pad = 0; pad < 2; ++pad) {
        measured_pad[pad] = engine::measure_pad(ideal_pad[pad], in.sensors.tactile, rng);
      }
    }
    if (k % wrist_every == 0) {
      const engine::Wrench ideal = scene.wrist_wrench();
      // Tared on the hand hanging open in the air, at every sample until the fingers close.
      if (phase == Phase::settle) tare = ideal;
      wrist = engine::measure_wrist(ideal, tare, in.sensors.wrist_force, in.sensors.wrist_torque,
                                    rng);
    }
    const double measured_grip = 0.5 * (measured_pad[0].normal_N + measured_pad[1].normal_N);

    // Policy and finger force loop, from the start of closing.
    if (phase != Phase::settle) {
      if (!policy_started || (k % policy_every == 0)) {
        policies::GripPolicyInput input;
        input.t_s = t;
        input.load_N = wrist.load_N();
        input.measured_grip_N = measured_grip;
        input.wrist_force_S = wrist.wrench.f_S;
        desired_grip = policy.update(input);
        policy_started = true;
      }
      if (k % controller_every == 0) actuator = controller.update(desired_grip, measured_grip);
    }

    // Arm and fingers.
    Eigen::Isometry3d T_W_H = T_W_H0;
    double lift = 0.0;
    if (phase == Phase::lift) lift = pr.lift_height_m * cosine_blend(in_phase / pr.lift_s);
    if (phase == Phase::hold) lift = pr.lift_height_m;
    T_W_H.translation().z() += lift;
    scene.set_hand_target(T_W_H);
    engine::FingerCommand cmd;
    switch (phase) {
      case Phase::settle: cmd = {engine::FingerMode::open, 0.0}; break;
      case Phase::close: cmd = {engine::FingerMode::close, desired_grip}; break;
      default: cmd = {engine::FingerMode::force, actuator}; break;
    }
    scene.command_fingers(cmd);

    scene.step();

    // Ideal state after the step: metrics and failure checks.
    for (int pad = 0; pad < 2; ++pad) {
      scene.pad_contacts(pad, contacts);
      ideal_pad[pad] = engine::pad_totals(contacts);
    }
    if (std::string why = scene.failure(); !why.empty()) {
      m.invalid_reason = why;
      break;
    }
    const double grip_now = 0.5 * (ideal_pad[0].normal_N + ideal_pad[1].normal_N);
    m.peak_grip_N = std::max(m.peak_grip_N, grip_now);
    m.peak_contact_N =
        std::max({m.peak_contact_N, ideal_pad[0].normal_N, ideal_pad[1].normal_N});
    const engine::BodyState obj = scene.object_state();
    const Eigen::Isometry3d T_W_Hnow = scene.hand_pose_W();
    const Eigen::Vector3d p_H = T_W_Hnow.inverse() * obj.T_W_B.translation();
    if (phase == Phase::lift || phase == Phase::hold) {
      if (!have_lift_reference) {
        p_lift_H = p_H;
        have_lift_reference = true;
      }
      slip_m = std::max(slip_m, (p_H - p_lift_H).norm());
    }
    if (trace && (k % trace_every == 0)) {
      TraceSample s;
      s.t_s = scene.time_s();
      s.phase = phase_name(phase);
      s.wrist_f_S = wrist.wrench.f_S;
      s.wrist_tau_S = wrist.wrench.tau_S;
      s.load_N = wrist.load_N();
      s.desired_grip_N = desired_grip;
      s.actuator_N = phase == Phase::settle ? 0.0 : (phase == Phase::close ? desired_grip : actuator);
      for (int pad = 0; pad < 2; ++pad) {
        s.pad_normal_N[pad] = measured_pad[pad].normal_N;
        s.pad_shear_P[pad] = measured_pad[pad].shear_P;
        s.ideal_pad_normal_N[pad] = ideal_pad[pad].normal_N;
      }
      s.object_p_W = obj.T_W_B.translation();
      s.hand_p_W = T_W_Hnow.translation();
      s.slip_mm = 1e3 * slip_m;
      trace(s);
    }
  }

  m.sim_s = scene.time_s();
  m.final_grip_N = 0.5 * (ideal_pad[0].normal_N + ideal_pad[1].normal_N);
  m.slip_mm = 1e3 * slip_m;
  m.lift_mm = 1e3 * (scene.object_state().T_W_B.translation().z() - z0_object);
  const bool lost = ideal_pad[0].normal_N <= pr.contact_threshold_N ||
                    ideal_pad[1].normal_N <= pr.contact_threshold_N;
  m.slipped = m.invalid_reason.empty() && (lost || slip_m > in.scene.object.slip_tolerance_m);
  m.damaged = in.scene.object.damage == engine::DamageKind::normal_force &&
              m.peak_contact_N > in.scene.object.damage_threshold_N;
  return m;
}

}  // namespace griplab::experiments
