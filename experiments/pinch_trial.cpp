#include "experiments/pinch_trial.h"

#include "engine/grasp/pinch_pregrasp.h"
#include "engine/input_error.h"
#include "engine/tactile_pad.h"
#include "experiments/force_window.h"
#include "experiments/pour_profile.h"
#include "experiments/slip_tracker.h"
#include "experiments/step_loop.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace griplab::experiments {
namespace {

using Phase = LiftPhase;

/// The pinch-lift protocol (trial_protocol.h) run on one PinchScene: the phase machine, the
/// policy and force loop, the arm and finger commands, and the metrics.
class PinchLift final {
 public:
  PinchLift(const TrialInputs& in, policies::GripPolicy& policy,
            policies::GripForceController& controller, const TraceSink& trace)
      : in_(in), pr_(in.protocol), policy_(policy), controller_(controller), trace_(trace),
        scene_(in.scene), dt_(scene_.time_step_s()),
        sensors_(in.sensors, dt_, kPads, in.seed),
        window_(kPads, static_cast<std::size_t>(std::max(1L, std::lround(in.scene.object.damage_window_s / dt_)))),
        pour_(in.protocol, in.seed),
        policy_every_(steps_per_sample(1.0 / policy.period_s(), dt_)),
        controller_every_(steps_per_sample(1.0 / controller.period_s(), dt_)),
        trace_every_(steps_per_sample(in.protocol.trace_rate_Hz, dt_)),
        arm_(in.protocol.arm_waypoints), T_W_H0_(scene_.initial_hand_pose_W()),
        z0_object_(scene_.object_state().T_W_B.translation().z()) {
    policy_.reset();
    controller_.reset();
    contacts_.reserve(256);
  }

  engine::TrialMetrics run(TrialTiming* timing);

  // The step loop's calls (step_loop.h).
  bool before_step(long k);
  bool after_step(long k);
  void emit_trace();

 private:
  static constexpr int kPads = 2;

  void enter(Phase next) {
    if (phase_ == Phase::close && next == Phase::squeeze) grasp_time_s_ = scene_.time_s() - phase_start_s_;
    phase_ = next;
    phase_start_s_ = scene_.time_s();
  }
  void advance_phase();
  void decide(long k);
  void command(double in_phase_s);
  void finish();

  const TrialInputs& in_;
  double grasp_time_s_ = std::numeric_limits<double>::quiet_NaN();
  const TrialProtocol& pr_;
  policies::GripPolicy& policy_;
  policies::GripForceController& controller_;
  const TraceSink& trace_;
  engine::PinchScene scene_;
  double dt_;
  SensorSampler sensors_;
  ForceWindow window_;
  PourProfile pour_;
  long policy_every_;
  long controller_every_;
  long trace_every_;
  ArmTrajectory arm_;
  Eigen::Isometry3d T_W_H0_;
  double z0_object_;

  Phase phase_ = Phase::settle;
  double phase_start_s_ = 0.0;
  std::vector<engine::TactileContact> contacts_;
  std::array<engine::PadTotals, kPads> ideal_pad_{};
  double desired_grip_N_ = 0.0;
  double actuator_N_ = 0.0;
  bool policy_started_ = false;
  SlipTracker slip_;
  engine::TrialMetrics m_;
};

engine::TrialMetrics PinchLift::run(TrialTiming* timing) {
  run_step_loop(*this, scene_, static_cast<bool>(trace_), trace_every_, timing);
  finish();
  return m_;
}

bool PinchLift::before_step(long k) {
  advance_phase();  // decided on the state after the previous step
  if (phase_ == Phase::done) return false;
  const double in_phase_s = scene_.time_s() - phase_start_s_;
  sensors_.sample(k, scene_, ideal_pad_, phase_ == Phase::settle);
  decide(k);
  command(in_phase_s);
  return true;
}

void PinchLift::advance_phase() {
  const double in_phase_s = scene_.time_s() - phase_start_s_;
  if (phase_ != Phase::close) {
    if (const Phase next = next_timed_phase(phase_, in_phase_s, pr_); next != phase_) enter(next);
    return;
  }
  if (ideal_pad_[0].normal_N > pr_.contact_threshold_N &&
      ideal_pad_[1].normal_N > pr_.contact_threshold_N) {
    // The force loop takes over from the closing motor's force limit.
    controller_.start(desired_grip_N_);
    enter(Phase::squeeze);
  } else if (in_phase_s >= pr_.close_timeout_s) {
    m_.invalid_reason = "the fingers did not reach the object within protocol.close_timeout_s";
    enter(Phase::done);
  }
}

/// Policy and finger force loop, from the start of closing, on the held readings.
void PinchLift::decide(long k) {
  if (phase_ == Phase::settle) return;
  const policies::Observation& seen = sensors_.observation(scene_.time_s());
  if (!policy_started_ || (k % policy_every_ == 0)) {
    desired_grip_N_ = policy_.update(seen);
    policy_started_ = true;
  }
  if (phase_ != Phase::close && k % controller_every_ == 0) {
    actuator_N_ = controller_.update(desired_grip_N_, seen.mean_normal_N());
  }
}

/// Arm, fingers and pour for the next step.
void PinchLift::command(double in_phase_s) {
  if (pr_.pour_mass_kg > 0.0 && phase_ == Phase::hold) {
    scene_.set_object_mass(in_.scene.object.mass_kg + pour_.poured_kg(in_phase_s));
  }
  scene_.set_hand_target(hand_target_W(phase_, in_phase_s, pr_, arm_, T_W_H0_));
  engine::FingerCommand cmd;
  switch (phase_) {
    case Phase::settle: cmd = {engine::FingerMode::open, 0.0}; break;
    case Phase::close: cmd = {engine::FingerMode::close, desired_grip_N_}; break;
    default: cmd = {engine::FingerMode::force, actuator_N_}; break;
  }
  scene_.command_fingers(cmd);
}

/// Ideal state after the step: metrics and failure checks; false once the trial is invalid.
bool PinchLift::after_step(long k) {
  for (int pad = 0; pad < kPads; ++pad) {
    scene_.tactile_contacts(pad, contacts_);
    ideal_pad_[static_cast<std::size_t>(pad)] = engine::pad_totals(contacts_);
  }
  if (std::string why = scene_.failure(); !why.empty()) {
    m_.invalid_reason = why;
    return false;
  }
  double mean_N[kPads];
  for (int pad = 0; pad < kPads; ++pad) {
    mean_N[pad] = window_.push(pad, k, ideal_pad_[static_cast<std::size_t>(pad)].normal_N);
  }
  m_.peak_grip_N = std::max(m_.peak_grip_N, 0.5 * (mean_N[0] + mean_N[1]));
  m_.peak_contact_N = std::max({m_.peak_contact_N, mean_N[0], mean_N[1]});
  const Eigen::Vector3d p_H = scene_.hand_pose_W().inverse() * scene_.object_state().T_W_B.translation();
  slip_.update(is_lifted(phase_), phase_ == Phase::hold, p_H);
  return true;
}

/// One sample of the time series, from the state after the last step.
void PinchLift::emit_trace() {
  const engine::WristReading& wrist = sensors_.wrist();
  TraceSample s;
  s.scene = &scene_;
  s.t_s = scene_.time_s();
  s.phase = phase_name(phase_);
  s.wrist_f_S = wrist.wrench.f_S;
  s.wrist_tau_S = wrist.wrench.tau_S;
  s.load_N = wrist.load_N();
  s.desired_grip_N = desired_grip_N_;
  s.actuator_N = phase_ == Phase::settle ? 0.0 : (phase_ == Phase::close ? desired_grip_N_ : actuator_N_);
  for (int pad = 0; pad < kPads; ++pad) {
    s.pad_normal_N[pad] = sensors_.tactile(pad).normal_N;
    s.pad_shear_P[pad] = sensors_.tactile(pad).shear_P;
    s.ideal_pad_normal_N[pad] = ideal_pad_[static_cast<std::size_t>(pad)].normal_N;
  }
  s.object_p_W = scene_.object_state().T_W_B.translation();
  s.hand_p_W = scene_.hand_pose_W().translation();
  s.slip_mm = 1e3 * slip_.since_lift_m();
  trace_(s);
}

/// The outcome from the state the trial ended in.
void PinchLift::finish() {
  m_.sim_s = scene_.time_s();
  if (in_.grasp_time_measure) m_.measures.push_back(grasp_time_s_);
  m_.final_grip_N = 0.5 * (ideal_pad_[0].normal_N + ideal_pad_[1].normal_N);
  m_.slip_mm = 1e3 * slip_.since_lift_m();
  m_.lift_mm = 1e3 * (scene_.object_state().T_W_B.translation().z() - z0_object_);
  const bool lost = ideal_pad_[0].normal_N <= pr_.contact_threshold_N ||
                    ideal_pad_[1].normal_N <= pr_.contact_threshold_N;
  // Slipped: out of the grasp (a pad without contact, or the object moved in the hand by more
  // than half a pad since the lift started), or slid more than the card allows after the lift.
  const bool left_grasp = lost || slip_.since_lift_m() > 0.5 * in_.scene.hand.pad_height_m;
  m_.slipped = m_.invalid_reason.empty() &&
               (left_grasp || slip_.since_hold_m() > in_.scene.object.slip_tolerance_m);
  m_.damaged = in_.scene.object.damage == engine::DamageKind::normal_force &&
               m_.peak_contact_N > in_.scene.object.damage_threshold_N;
}

}  // namespace

engine::TrialMetrics no_grasp_metrics(const std::string& reason) {
  engine::TrialMetrics m;
  m.no_grasp = true;
  m.invalid_reason = "no grasp: " + reason;
  return m;
}

engine::TrialMetrics run_pinch_trial(const TrialInputs& in, policies::GripPolicy& policy,
                                     policies::GripForceController& controller,
                                     const TraceSink& trace, TrialTiming* timing) {
  require_valid(in.protocol, in.sensors, in.scene.world.time_step_s);
  if (in.grasp_source != engine::GraspSource::prediction && in.grasp_source != engine::GraspSource::oracle) {
    PinchLift trial(in, policy, controller, trace);
    return trial.run(timing);
  }
  const engine::PinchPregraspResult pregrasp = engine::predict_pinch_pregrasp(
      in.scene, in.prediction, in.grasp_source == engine::GraspSource::oracle, camera_noise_seed(in.seed));
  if (!pregrasp.pregrasp) return no_grasp_metrics(pregrasp.no_grasp_reason);
  TrialInputs placed = in;
  placed.scene.pregrasp = pregrasp.pregrasp;
  PinchLift trial(placed, policy, controller, trace);
  return trial.run(timing);
}

}  // namespace griplab::experiments
