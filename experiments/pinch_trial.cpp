#include "experiments/pinch_trial.h"

#include "engine/input_error.h"
#include "engine/random.h"
#include "engine/tactile_pad.h"
#include "engine/wrist_load_cell.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

namespace griplab::experiments {
namespace {

constexpr std::uint64_t kPourStream = 0x9047F10ULL;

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
                                     const TraceSink& trace, TrialTiming* timing) {
  std::vector<std::string> problems = in.protocol.validate(in.scene.world.time_step_s);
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

  // Pour profile: cumulative fraction of pour_mass_kg at the end of each equal time slice.
  std::vector<double> pour_fraction(static_cast<std::size_t>(pr.pour_segments) + 1, 0.0);
  if (pr.pour_mass_kg > 0.0) {
    engine::Rng pour_rng(engine::splitmix64(in.seed ^ kPourStream));
    for (std::size_t i = 1; i < pour_fraction.size(); ++i) {
      pour_fraction[i] = pour_fraction[i - 1] + 1.0 + pr.pour_rate_variation * pour_rng.uniform(-1.0, 1.0);
    }
    for (double& f : pour_fraction) f /= pour_fraction.back();
  }
  const double base_mass_kg = in.scene.object.mass_kg;
  const auto poured_kg = [&](double t_in_hold) {
    const double s = std::clamp((t_in_hold - pr.pour_start_s) / pr.pour_s, 0.0, 1.0);
    const double x = s * pr.pour_segments;
    const auto i = std::min(static_cast<std::size_t>(x), pour_fraction.size() - 2);
    const double frac = pour_fraction[i] + (x - static_cast<double>(i)) * (pour_fraction[i + 1] - pour_fraction[i]);
    return pr.pour_mass_kg * frac;
  };

  // Force metrics (peak grip, peak contact, damage) use the pad normal force averaged over
  // object.damage_window_s, kept in a ring buffer sized once here.
  const auto window = static_cast<std::size_t>(
      std::max(1L, std::lround(in.scene.object.damage_window_s / dt)));
  std::vector<double> window_N[2] = {std::vector<double>(window, 0.0),
                                     std::vector<double>(window, 0.0)};
  double window_sum_N[2] = {0.0, 0.0};

  engine::TrialMetrics m;
  std::vector<engine::TactileContact> contacts;
  contacts.reserve(256);
  engine::PadTotals ideal_pad[2];
  engine::PadTotals measured_pad[2];
  engine::Wrench tare;
  engine::WristReading wrist;
  double desired_grip = 0.0;
  double actuator = 0.0;
  bool policy_started = false;
  // Object position in the hand frame when the lift starts and when the hold starts, and the
  // largest displacement since each.
  std::optional<Eigen::Vector3d> p_lift_H;
  std::optional<Eigen::Vector3d> p_hold_H;
  double slip_m = 0.0;
  double hold_slip_m = 0.0;

  const auto loop_start = std::chrono::steady_clock::now();
  long steps = 0;
  Phase phase = Phase::settle;
  double phase_start_s = 0.0;
  const auto enter = [&](Phase next) {
    phase = next;
    phase_start_s = scene.time_s();
  };

  // One sample of the time series, from the state after the last step.
  long last_traced_step = -1;
  const auto emit_trace = [&](const Eigen::Vector3d& object_p_W, const Eigen::Vector3d& hand_p_W) {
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
    s.object_p_W = object_p_W;
    s.hand_p_W = hand_p_W;
    s.slip_mm = 1e3 * slip_m;
    trace(s);
  };

  for (long k = 0; phase != Phase::done; ++k) {
    const double t = scene.time_s();
    // Phase transitions (decided on the state after the previous step).
    switch (phase) {
      case Phase::settle:
        if (t - phase_start_s >= pr.settle_s) enter(Phase::close);
        break;
      case Phase::close:
        if (ideal_pad[0].normal_N > pr.contact_threshold_N &&
            ideal_pad[1].normal_N > pr.contact_threshold_N) {
          // The force loop takes over from the closing motor's force limit.
          controller.start(desired_grip);
          enter(Phase::squeeze);
        } else if (t - phase_start_s >= pr.close_timeout_s) {
          m.invalid_reason = "the fingers did not reach the object within protocol.close_timeout_s";
          enter(Phase::done);
        }
        break;
      case Phase::squeeze:
        if (t - phase_start_s >= pr.squeeze_s) enter(Phase::lift);
        break;
      case Phase::lift:
        if (t - phase_start_s >= pr.lift_s) enter(Phase::hold);
        break;
      case Phase::hold:
        if (t - phase_start_s >= pr.hold_s) enter(Phase::done);
        break;
      case Phase::done: break;
    }
    if (phase == Phase::done) break;
    const double in_phase = t - phase_start_s;  // time in the (possibly new) phase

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
      if (phase != Phase::close && k % controller_every == 0) {
        actuator = controller.update(desired_grip, measured_grip);
      }
    }

    // Arm and fingers.
    if (pr.pour_mass_kg > 0.0 && phase == Phase::hold) {
      scene.set_object_mass(base_mass_kg + poured_kg(in_phase));
    }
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
    ++steps;

    // Ideal state after the step: metrics and failure checks.
    for (int pad = 0; pad < 2; ++pad) {
      scene.pad_contacts(pad, contacts);
      ideal_pad[pad] = engine::pad_totals(contacts);
    }
    if (std::string why = scene.failure(); !why.empty()) {
      m.invalid_reason = why;
      break;
    }
    double mean_N[2];
    for (int pad = 0; pad < 2; ++pad) {
      double& slot = window_N[pad][static_cast<std::size_t>(k) % window];
      window_sum_N[pad] += ideal_pad[pad].normal_N - slot;
      slot = ideal_pad[pad].normal_N;
      mean_N[pad] = window_sum_N[pad] / static_cast<double>(window);
    }
    m.peak_grip_N = std::max(m.peak_grip_N, 0.5 * (mean_N[0] + mean_N[1]));
    m.peak_contact_N = std::max({m.peak_contact_N, mean_N[0], mean_N[1]});
    const engine::BodyState obj = scene.object_state();
    const Eigen::Isometry3d T_W_Hnow = scene.hand_pose_W();
    const Eigen::Vector3d p_H = T_W_Hnow.inverse() * obj.T_W_B.translation();
    if (phase == Phase::lift || phase == Phase::hold) {
      if (!p_lift_H) p_lift_H = p_H;
      slip_m = std::max(slip_m, (p_H - *p_lift_H).norm());
    }
    if (phase == Phase::hold) {
      if (!p_hold_H) p_hold_H = p_H;
      hold_slip_m = std::max(hold_slip_m, (p_H - *p_hold_H).norm());
    }
    if (trace && (k % trace_every == 0)) {
      emit_trace(obj.T_W_B.translation(), T_W_Hnow.translation());
      last_traced_step = steps;
    }
  }
  // The series ends where the trial ended, also when its last step fell between two samples.
  if (trace && last_traced_step != steps && steps > 0) {
    emit_trace(scene.object_state().T_W_B.translation(), scene.hand_pose_W().translation());
  }

  if (timing) {
    timing->steps = steps;
    timing->bullet_s = scene.bullet_wall_s();
    timing->loop_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  }
  m.sim_s = scene.time_s();
  m.final_grip_N = 0.5 * (ideal_pad[0].normal_N + ideal_pad[1].normal_N);
  m.slip_mm = 1e3 * slip_m;
  m.lift_mm = 1e3 * (scene.object_state().T_W_B.translation().z() - z0_object);
  const bool lost = ideal_pad[0].normal_N <= pr.contact_threshold_N ||
                    ideal_pad[1].normal_N <= pr.contact_threshold_N;
  // Slipped: out of the grasp (a pad without contact, or the object moved in the hand by more
  // than half a pad since the lift started), or slid more than the card allows after the lift.
  const bool left_grasp = lost || slip_m > 0.5 * in.scene.hand.pad_height_m;
  m.slipped = m.invalid_reason.empty() &&
              (left_grasp || hold_slip_m > in.scene.object.slip_tolerance_m);
  m.damaged = in.scene.object.damage == engine::DamageKind::normal_force &&
              m.peak_contact_N > in.scene.object.damage_threshold_N;
  return m;
}

}  // namespace griplab::experiments
