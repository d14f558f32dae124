#include "experiments/hand_trial.h"

#include "engine/input_error.h"
#include "engine/tactile_pad.h"
#include "experiments/force_window.h"
#include "experiments/hold_checks.h"
#include "experiments/release_watch.h"
#include "experiments/slip_tracker.h"
#include "experiments/step_loop.h"
#include "policies/policy_registry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

namespace griplab::experiments {
namespace {

using Phase = LiftPhase;

class HandLift final {
 public:
  HandLift(const HandTrialInputs& in, const HandTraceSink& trace)
      : in_(in), trace_(trace),
        trace_every_(steps_per_sample(in.protocol.trace_rate_Hz, in.scene.world.time_step_s)),
        pr_(in.protocol), scene_(in.scene), dt_(scene_.time_step_s()),
        fingers_(scene_.tactile_sensor_count()),
        sensors_(in.sensors, dt_, fingers_, in.seed),
        window_(fingers_, static_cast<std::size_t>(std::max(1L, std::lround(in.scene.object.damage_window_s / dt_)))),
        q_pre_(scene_.to_hand_order(scene_.card().pre_grasp_posture_rad)),
        arm_(in.protocol.arm_waypoints), T_W_B0_(scene_.initial_hand_pose_W()),
        z0_object_(scene_.object_state().T_W_B.translation().z()),
        s_(static_cast<std::size_t>(fingers_), 0.0), s_touch_(s_), touching_(s_.size(), false),
        ideal_(s_.size()) {
    build_finger_directions();
    contacts_.reserve(64);
    if (in.policy != kPrecomputedSqueeze) {
      policy_ = policies::make_hand_policy(in.policy, in.policy_params, {scene_.hand().num_joints(), fingers_, in.synergy});
      policy_every_ = steps_per_sample(1.0 / policy_->period_s(), dt_);
      observation_.J_W.resize(static_cast<std::size_t>(fingers_));
      policy_closes_ = policy_->closes_hand();
    }
    if (in.protocol.receiver.active()) {
      pull_.emplace(in.protocol.receiver, in.scene.object.mass_kg * -in.scene.world.gravity_z_m_s2);
    }
  }

  engine::TrialMetrics run(TrialTiming* timing);

  // The step loop's calls (step_loop.h).
  bool before_step(long k);
  bool after_step(long k);
  void emit_trace();

 private:
  void build_finger_directions();
  void enter(Phase next) {
    if (phase_ == Phase::settle && next != Phase::settle) record_others();
    if (phase_ == Phase::lift && next != Phase::lift) lift_end_s_ = scene_.time_s();
    if (policy_ && next == (policy_closes_ ? Phase::close : Phase::lift)) {
      q_command_ = closed_posture();
      policy_->start(scene_.hand().joints().q, q_command_);
    }
    if (phase_ == Phase::close && next == Phase::squeeze) grasp_time_s_ = scene_.time_s() - phase_start_s_;
    if (next == Phase::place) {
      judge_handoff();
      T_W_H_place_ = T_W_H_last_;
      watch_.place_started(scene_.time_s());
    }
    phase_ = next;
    phase_start_s_ = scene_.time_s();
  }
  /// Where the other objects rest once the scene has settled.
  void record_others() {
    others_settled_W_.clear();
    for (int i = 0; i < scene_.other_object_count(); ++i) {
      others_settled_W_.push_back(scene_.other_object_state(i).T_W_B.translation());
    }
  }
  /// The largest displacement of any other object since it settled [mm]; NaN before that.
  [[nodiscard]] double others_moved_mm() const {
    if (others_settled_W_.empty()) return std::numeric_limits<double>::quiet_NaN();
    double worst_m = 0.0;
    for (int i = 0; i < scene_.other_object_count(); ++i) {
      const Eigen::Vector3d p_W = scene_.other_object_state(i).T_W_B.translation();
      worst_m = std::max(worst_m, (p_W - others_settled_W_[static_cast<std::size_t>(i)]).norm());
    }
    return 1e3 * worst_m;
  }
  void advance_phase();
  void command(double in_phase_s);
  /// The hand policy's turn: its observation, its update, its joint command.
  void run_policy();
  /// The pre-computed squeeze's joint targets: q_pre + sum_f s_f delta_f.
  [[nodiscard]] Eigen::VectorXd closed_posture() const;
  [[nodiscard]] bool policy_commands() const {
    if (!policy_ || phase_ == Phase::settle || phase_ == Phase::done) return false;
    return policy_closes_ || is_carried(phase_);
  }
  /// The arm's target: the lift protocol's, or in the place and release phases the pose the
  /// hold left, lowered by the place phase until the policy released.
  [[nodiscard]] Eigen::Isometry3d arm_target_W(double in_phase_s);
  /// The receiver's pull after the lift, plus the push [N].
  [[nodiscard]] Eigen::Vector3d external_force_W();
  /// Slipped or held, from the grasp as it is now (the trial's outcome when the object is
  /// handed on, else at the end).
  void judge_handoff();
  [[nodiscard]] int touching_now() const;
  [[nodiscard]] std::vector<double> protocol_measures() const;
  void finish();
  /// Finger f's normal target from the hand policy (along its sensor's z), NaN without one.
  [[nodiscard]] double target_normal_N(int f) const;
  [[nodiscard]] int touching_count() const {
    return static_cast<int>(std::count(touching_.begin(), touching_.end(), true));
  }

  const HandTrialInputs& in_;
  const HandTraceSink& trace_;
  long trace_every_;
  const TrialProtocol& pr_;
  engine::HandScene scene_;
  double dt_;
  int fingers_;
  SensorSampler sensors_;
  ForceWindow window_;
  Eigen::VectorXd q_pre_;
  std::vector<Eigen::VectorXd> delta_;  ///< per finger: delta_q_grasp on its joints only
  ArmTrajectory arm_;
  Eigen::Isometry3d T_W_B0_;
  double z0_object_;
  int thumb_ = -1;

  Phase phase_ = Phase::settle;
  double phase_start_s_ = 0.0;
  double lift_end_s_ = -1.0;  ///< when the lift ended; < 0 before
  std::vector<double> s_;        ///< squeeze step per finger
  std::vector<double> s_touch_;  ///< step at first contact
  std::vector<bool> touching_;
  std::vector<engine::PadTotals> ideal_;
  std::vector<engine::TactileContact> contacts_;
  SlipTracker slip_;
  HoldChecks hold_checks_;
  std::vector<Eigen::Vector3d> others_settled_W_;
  engine::TrialMetrics m_;

  std::unique_ptr<policies::HandPolicy> policy_;  ///< null: the pre-computed squeeze
  long policy_every_ = 1;
  policies::HandObservation observation_;
  Eigen::VectorXd q_command_;
  std::array<Eigen::Vector3d, 3> hand_p_W_{};  ///< the last three arm targets, newest first
  long targets_set_ = 0;
  bool policy_closes_ = false;  ///< the policy commands the close (HandPolicy::closes_hand)

  // Place and handover.
  Eigen::Isometry3d T_W_H_last_ = Eigen::Isometry3d::Identity();   ///< the last arm target
  Eigen::Isometry3d T_W_H_place_ = Eigen::Isometry3d::Identity();  ///< at the place phase's start
  double place_depth_m_ = 0.0;  ///< how far the place phase has lowered the hand
  std::optional<ReceiverPull> pull_;
  ReleaseWatch watch_;
  bool judged_ = false;
  bool handoff_slipped_ = false;
  double grasp_time_s_ = std::numeric_limits<double>::quiet_NaN();
};

void HandLift::build_finger_directions() {
  const engine::HandCardSpec& card = scene_.card();
  const Eigen::VectorXd delta = scene_.to_hand_order(card.delta_q_grasp_rad);
  for (int f = 0; f < fingers_; ++f) {
    const engine::FingerSpec& finger = card.fingers[static_cast<std::size_t>(f)];
    Eigen::VectorXd d = Eigen::VectorXd::Zero(delta.size());
    for (const std::string& joint : finger.joints) {
      const int j = scene_.hand().joint_index(joint);
      d[j] = delta[j];
    }
    delta_.push_back(d);
    if (finger.name == "thumb") thumb_ = f;
  }
}

engine::TrialMetrics HandLift::run(TrialTiming* timing) {
  run_step_loop(*this, scene_, static_cast<bool>(trace_), trace_every_, timing);
  finish();
  return m_;
}

bool HandLift::before_step(long k) {
  advance_phase();
  if (phase_ == Phase::done) return false;
  sensors_.sample(k, scene_, ideal_, phase_ == Phase::settle);
  const policies::Observation& seen = sensors_.observation(scene_.time_s());
  for (int f = 0; f < fingers_; ++f) {
    const auto i = static_cast<std::size_t>(f);
    if (phase_ == Phase::close && !touching_[i] &&
        seen.tactile[i].normal_N > pr_.contact_threshold_N) {
      touching_[i] = true;
      s_touch_[i] = s_[i];
    }
  }
  if (policy_commands() && k % policy_every_ == 0) {
    run_policy();
    watch_.stage(scene_.time_s(), policy_->stage() == policies::HandPolicyStage::releasing);
  }
  command(scene_.time_s() - phase_start_s_);
  if (lift_end_s_ >= 0.0) scene_.apply_object_force(external_force_W());
  return true;
}

Eigen::Vector3d HandLift::external_force_W() {
  const double since_lift_end_s = scene_.time_s() - lift_end_s_;
  Eigen::Vector3d f_W = pr_.push.force_W(since_lift_end_s);
  if (pull_) {
    const bool was_pulling = pull_->started();
    const engine::BodyState o = scene_.object_state();
    f_W += pull_->force_W(since_lift_end_s, o.T_W_B.translation(), o.v_W);
    if (pull_->started() && !was_pulling) {
      judge_handoff();
      watch_.pull_started(scene_.time_s());
    }
  }
  return f_W;
}

void HandLift::run_policy() {
  observation_.sensors = sensors_.observation(scene_.time_s());
  observation_.q = scene_.hand().joints().q;
  for (int f = 0; f < fingers_; ++f) {
    const int link = scene_.tip_link(f);
    const Eigen::Vector3d p_L = scene_.hand().link_pose_W(link).inverse() * scene_.tactile_pose_W(f).translation();
    observation_.J_W[static_cast<std::size_t>(f)] = scene_.hand().jacobian_W(link, p_L).topRows<3>();
  }
  observation_.carrying = is_carried(phase_);
  observation_.hand_acceleration_W =
      targets_set_ >= 3 ? Eigen::Vector3d((hand_p_W_[0] - 2.0 * hand_p_W_[1] + hand_p_W_[2]) / (dt_ * dt_))
                        : Eigen::Vector3d::Zero();
  q_command_ = policy_->update(observation_);
}

void HandLift::advance_phase() {
  const double in_phase_s = scene_.time_s() - phase_start_s_;
  if (phase_ == Phase::place && watch_.released()) {
    enter(Phase::release);
    return;
  }
  if (phase_ == Phase::close && policy_closes_) {
    if (policy_->stage() != policies::HandPolicyStage::closing) {
      enter(Phase::squeeze);
    } else if (in_phase_s >= pr_.close_timeout_s) {
      m_.invalid_reason = "the hand policy did not make its grasp within protocol.close_timeout_s";
      enter(Phase::done);
    }
    return;
  }
  if (phase_ != Phase::close) {
    if (const Phase next = next_timed_phase(phase_, in_phase_s, pr_); next != phase_) enter(next);
    return;
  }
  if (touching_count() < fingers_ && in_phase_s < pr_.close_timeout_s) return;
  const bool thumb = thumb_ < 0 || touching_[static_cast<std::size_t>(thumb_)];
  if (touching_count() >= 2 && thumb) {
    enter(Phase::squeeze);
  } else {
    m_.invalid_reason = "the fingers did not reach the object within protocol.close_timeout_s";
    enter(Phase::done);
  }
}

void HandLift::command(double in_phase_s) {
  for (int f = 0; f < fingers_; ++f) {
    const auto i = static_cast<std::size_t>(f);
    if (phase_ == Phase::close && !touching_[i]) s_[i] += pr_.squeeze_rate_per_s * dt_;
    if (phase_ == Phase::squeeze && touching_[i] && !policy_) {
      const double ramp = pr_.squeeze_s > 0.0 ? cosine_blend(in_phase_s / pr_.squeeze_s) : 1.0;
      s_[i] = s_touch_[i] + pr_.squeeze_extra * ramp;
    }
  }
  scene_.hand().set_joint_targets(policy_commands() ? q_command_ : closed_posture());
  const Eigen::Isometry3d T_W_H = arm_target_W(in_phase_s);
  T_W_H_last_ = T_W_H;
  scene_.set_hand_target(T_W_H);
  hand_p_W_ = {T_W_H.translation(), hand_p_W_[0], hand_p_W_[1]};
  ++targets_set_;
}

Eigen::Isometry3d HandLift::arm_target_W(double in_phase_s) {
  if (phase_ != Phase::place && phase_ != Phase::release) return hand_target_W(phase_, in_phase_s, pr_, arm_, T_W_B0_);
  if (phase_ == Phase::place && !watch_.released()) place_depth_m_ = place_depth_m(in_phase_s, pr_.place_speed_m_s);
  Eigen::Isometry3d T_W_H = T_W_H_place_;
  T_W_H.translation().z() -= place_depth_m_;
  return T_W_H;
}

Eigen::VectorXd HandLift::closed_posture() const {
  Eigen::VectorXd q = q_pre_;
  for (int f = 0; f < fingers_; ++f) q += s_[static_cast<std::size_t>(f)] * delta_[static_cast<std::size_t>(f)];
  return q;
}

bool HandLift::after_step(long k) {
  double sum_N = 0.0;
  for (int f = 0; f < fingers_; ++f) {
    scene_.tactile_contacts(f, contacts_);
    ideal_[static_cast<std::size_t>(f)] = engine::pad_totals(contacts_);
    const double mean_N = window_.push(f, k, ideal_[static_cast<std::size_t>(f)].normal_N);
    m_.peak_contact_N = std::max(m_.peak_contact_N, mean_N);
    sum_N += mean_N;
  }
  m_.peak_grip_N = std::max(m_.peak_grip_N, sum_N / fingers_);
  if (std::string why = scene_.failure(); !why.empty()) {
    m_.invalid_reason = why;
    return false;
  }
  const Eigen::Isometry3d T_H_O = scene_.hand_pose_W().inverse() * scene_.object_state().T_W_B;
  const bool handed_on = pull_ && pull_->started();
  slip_.update(is_lifted(phase_) && !handed_on, phase_ == Phase::hold && !handed_on, T_H_O.translation(),
               Eigen::Quaterniond(T_H_O.linear()));
  if (phase_ == Phase::place) watch_.support(scene_.time_s(), scene_.table_normal_force_N(), pr_.contact_threshold_N);
  if (phase_ == Phase::hold && !handed_on && scene_.time_s() - phase_start_s_ >= pr_.hold_s - kHoldCheckWindow_s) {
    const engine::ObjectSpec& o = in_.scene.object;
    hold_checks_.add(scene_, o.mass_kg, o.mu, in_.scene.world.gravity_z_m_s2);
  }
  return true;
}

double HandLift::target_normal_N(int f) const {
  if (!policy_commands()) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d z_T_W = scene_.tactile_pose_W(f).linear().col(2);
  return policy_->target_forces_W()[static_cast<std::size_t>(f)].dot(z_T_W);
}

void HandLift::emit_trace() {
  HandTraceSample s;
  s.t_s = scene_.time_s();
  s.phase = phase_name(phase_);
  s.wrist = sensors_.wrist().wrench;
  for (int f = 0; f < fingers_; ++f) {
    s.tactile.push_back(sensors_.tactile(f));
    s.ideal_normal_N.push_back(ideal_[static_cast<std::size_t>(f)].normal_N);
    s.target_normal_N.push_back(target_normal_N(f));
  }
  const engine::JointReadings joints = scene_.hand().joints();
  s.q = joints.q;
  s.servo_effort = joints.servo_effort;
  s.object_p_W = scene_.object_state().T_W_B.translation();
  s.hand_p_W = scene_.hand_pose_W().translation();
  s.slip_mm = 1e3 * slip_.since_lift_m();
  if (policy_commands()) s.estimate = policy_->estimate();
  s.scene = &scene_;
  trace_(s);
}

int HandLift::touching_now() const {
  int touching = 0;
  for (const engine::PadTotals& t : ideal_) touching += t.normal_N > pr_.contact_threshold_N ? 1 : 0;
  return touching;
}

void HandLift::judge_handoff() {
  if (judged_) return;
  judged_ = true;
  const bool lost = touching_now() < 2 || slip_.since_lift_m() > kHandLiftSlipLimit_m;
  handoff_slipped_ = lost || slip_.since_hold_m() > in_.scene.object.slip_tolerance_m;
}

std::vector<double> HandLift::protocol_measures() const {
  std::vector<double> m;
  if (in_.place_measures) {
    const std::vector<double> place = pr_.places() ? watch_.place_measures(touching_now() == 0)
                                                   : std::vector<double>(kPlaceMeasureKeys.size(), ReleaseWatch::kNaN);
    m.insert(m.end(), place.begin(), place.end());
  }
  if (in_.handover_measures) {
    const ObjectReceiver& rx = pr_.receiver;
    const std::vector<double> handover =
        rx.active() ? watch_.handover_measures(rx.angle_from_gravity_rad() * 180.0 / std::numbers::pi, rx.weights)
                    : std::vector<double>(kHandoverMeasureKeys.size(), ReleaseWatch::kNaN);
    m.insert(m.end(), handover.begin(), handover.end());
  }
  if (in_.grasp_time_measure) m.push_back(grasp_time_s_);
  return m;
}

void HandLift::finish() {
  m_.sim_s = scene_.time_s();
  double sum_N = 0.0;
  for (const engine::PadTotals& t : ideal_) sum_N += t.normal_N;
  m_.final_grip_N = sum_N / fingers_;
  m_.slip_mm = 1e3 * slip_.since_lift_m();
  m_.lift_mm = 1e3 * (scene_.object_state().T_W_B.translation().z() - z0_object_);
  judge_handoff();
  m_.slipped = m_.invalid_reason.empty() && handoff_slipped_;
  m_.measures = hold_checks_.measures();
  m_.measures.push_back(slip_.rotation_since_lift_rad() * 180.0 / std::numbers::pi);
  if (scene_.other_object_count() > 0) m_.measures.push_back(others_moved_mm());
  for (const double x : protocol_measures()) m_.measures.push_back(x);
  m_.damaged = in_.scene.object.damage == engine::DamageKind::normal_force &&
               m_.peak_contact_N > in_.scene.object.damage_threshold_N;
}

}  // namespace

engine::TrialMetrics run_hand_trial(const HandTrialInputs& in, const HandTraceSink& trace,
                                    TrialTiming* timing) {
  require_valid(in.protocol, in.sensors, in.scene.world.time_step_s);
  HandTrialInputs placed = in;
  // A synergy grasps with its own fingers: the automatic pre-grasp puts the object between them.
  if (in.synergy && placed.scene.grasp_fingers.empty()) placed.scene.grasp_fingers = in.synergy->sensors();
  if (in.grasp_source == engine::GraspSource::prediction || in.grasp_source == engine::GraspSource::oracle) {
    const bool oracle = in.grasp_source == engine::GraspSource::oracle;
    const engine::HandPregrasp pregrasp =
        engine::predict_hand_pregrasp(in.scene, in.prediction, oracle, camera_noise_seed(in.seed));
    if (!pregrasp.T_W_B) return no_grasp_metrics(pregrasp.no_grasp_reason);
    placed.scene.palm_T_W_B = pregrasp.T_W_B;
  }
  HandLift trial(placed, trace);
  return trial.run(timing);
}

}  // namespace griplab::experiments
