#pragma once
// One lift trial of an articulated hand (engine::HandScene) under the pre-computed squeeze
// baseline (TacDexGrasp's comparison [10]: position control to a squeezed posture, no force
// feedback), all times in s of simulated time:
//
//   settle   the hand waits at the pre-grasp, the object settles on the table    (settle_s)
//   close    each finger's step s grows at squeeze_rate_per_s along its part of the card's
//            delta_q_grasp until its fingertip sensor reads more than contact_threshold_N
//            (TacDexGrasp Algorithm 1, lines 2-6); at most close_timeout_s
//   squeeze  every touching finger's s grows by squeeze_extra, on a cosine profile  (squeeze_s)
//   lift     the palm rises lift_height_m on a cosine profile                       (lift_s)
//   transport the arm follows protocol.arm_waypoints from the lifted pose (arm_trajectory.h)
//   hold     the palm stays still                                                  (hold_s)
//
// protocol.push_* (object_push.h) pushes the object's centre of mass for push_duration_s,
// push_start_s after the lift ends (in the transport or the hold).
//
// Joint targets are q = q_pregrasp + sum over fingers of s_f * delta_q_grasp restricted to the
// finger's joints. The close ends when every finger touches, or at the timeout with the thumb
// and at least one other finger touching; otherwise the trial is `invalid` ("the fingers did
// not reach the object"). Metrics from the ideal fingertip forces, each averaged over the
// object's damage window: peak_grip_N the largest mean over the fingers, peak_contact_N the
// largest single fingertip, final_grip_N the mean at the end. Slipped: at the end fewer than
// two fingertips touch, or the object moved in the palm frame by more than
// object.slip_tolerance_m during the hold, or by more than 20 mm since the lift started.
// Measures (TrialMetrics::measures): the static-hold checks of hold_checks.h.
//
// With a hand policy (`policy.name` = "tacdexgrasp", policies/hand_policy.h) the close is the
// same (Algorithm 1's grasping stage); the squeeze phase then adds nothing (the fingers hold
// where they touched, for squeeze_s), and from the start of the lift the policy commands the
// joints every policy.period_s (Algorithm 1's transport loop): lift, transport and hold. It
// reads the sampled tactile sensors, the joint positions (ideal encoders), each fingertip
// sensor's Jacobian from the hand model, and the commanded hand acceleration (the second
// difference of the arm's targets). A policy that closes the hand itself
// (HandPolicy::closes_hand, the tactile synergy controller) commands the joints from the start
// of the close on; the close ends when it reports `grasping`, or at close_timeout_s as
// `invalid`; the squeeze phase is its grasp on the table.
//
// Place and handover (trial_protocol.h, object_receiver.h): after the hold the place phase
// lowers the hand until the policy reports RELEASE and the release phase keeps it there; a
// receiver pulls the object after the lift. The outcome is then judged when the object is
// handed on (the start of the place phase or of the pull), not at the end, and slip is
// measured up to that moment; the release_watch.h measures say how the hand let go.

#include "engine/grasp/hand_pregrasp.h"
#include "engine/hand_scene.h"
#include "engine/trial_outcome.h"
#include "experiments/pinch_trial.h"
#include "experiments/sensor_sampler.h"
#include "experiments/trial_protocol.h"
#include "policies/hand_policy.h"
#include "policies/param_fields.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace griplab::experiments {

/// The protocol's own position-controlled squeeze: no hand policy object.
inline constexpr const char* kPrecomputedSqueeze = "precomputed_squeeze";

struct HandTrialInputs {
  engine::HandSceneSpec scene;
  std::string policy = kPrecomputedSqueeze;  ///< or a hand policy's registry name
  policies::ParamValues policy_params;       ///< its keys without "policy."
  TrialProtocol protocol;
  SensorSuite sensors;
  std::uint64_t seed = 0;
  /// prediction or oracle: the pre-grasp from engine/grasp/hand_pregrasp.h, replacing the
  /// scene's; no pre-grasp ends the trial as no_grasp. The others leave the scene's as it is.
  engine::GraspSource grasp_source = engine::GraspSource::bounding_box;
  engine::GraspPredictionSettings prediction;
  /// grasp.synergy's postures for a grasp-size policy (tactile_synergy); null without one.
  std::shared_ptr<const policies::GraspSynergy> synergy;
  /// The measure groups of the experiment (release_watch.h), NaN where this trial has none:
  /// every trial of one experiment has the same measure columns.
  bool place_measures = false;
  bool handover_measures = false;
  bool grasp_time_measure = false;  ///< kGraspTimeKey, last (a league's column)
};

/// One row of a hand trial's time series (`griplab trace`), the state after a step.
struct HandTraceSample {
  double t_s = 0.0;
  const char* phase = "";
  engine::Wrench wrist;                   ///< tared, as measured, frame S
  std::vector<engine::PadTotals> tactile;  ///< per finger, as measured (sensor frame T)
  std::vector<double> ideal_normal_N;      ///< per finger
  std::vector<double> target_normal_N;     ///< per finger, a hand policy's target; NaN without
  policies::GraspEstimate estimate;        ///< the hand policy's mu and load; NaN without
  Eigen::VectorXd q;                       ///< joint positions, the hand's joint order [rad]
  Eigen::VectorXd servo_effort;            ///< servo torques of the last step [N m]
  Eigen::Vector3d object_p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d hand_p_W = Eigen::Vector3d::Zero();
  double slip_mm = 0.0;
  /// The live scene, for observers that need more than this sample (snapshots); valid only
  /// during the call.
  const engine::HandScene* scene = nullptr;
};

using HandTraceSink = std::function<void(const HandTraceSample&)>;

/// Largest slide since the lift start that still counts as held, whatever the card's
/// hold tolerance [m].
inline constexpr double kHandLiftSlipLimit_m = 0.02;

/// Runs the trial. `trace`, if set, receives one sample every 1/protocol.trace_rate_Hz and
/// the final state. Throws InputError if the scene cannot be built.
/// `timing`, if set, receives the loop's wall times.
[[nodiscard]] engine::TrialMetrics run_hand_trial(const HandTrialInputs& inputs,
                                                  const HandTraceSink& trace = {},
                                                  TrialTiming* timing = nullptr);

}  // namespace griplab::experiments
