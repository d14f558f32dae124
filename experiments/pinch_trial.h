#pragma once
// One closed-loop pinch trial: scene + arm protocol + sensors + grip policy, to an outcome.
//
// Composition only: the physics is engine::PinchScene, the readings come from a
// SensorSampler (sensor_sampler.h: each channel at its own rate, sample and hold), the
// decisions from a policies::GripPolicy called every policy.period_s() on the held
// Observation, and the finger force from a policies::GripForceController.
// Metrics come from the ideal (noise-free) state; the policy sees only noisy readings.

#include "engine/grasp/grasp_source.h"
#include "engine/pinch_scene.h"
#include "engine/random.h"
#include "engine/trial_outcome.h"
#include "experiments/sensor_sampler.h"
#include "experiments/trial_protocol.h"
#include "policies/grip_force_controller.h"
#include "policies/grip_policy.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <string>

namespace griplab::experiments {

/// One row of a trial's time series (`griplab trace`).
struct TraceSample {
  double t_s = 0.0;
  const char* phase = "";
  Eigen::Vector3d wrist_f_S = Eigen::Vector3d::Zero();    ///< tared, as measured [N]
  Eigen::Vector3d wrist_tau_S = Eigen::Vector3d::Zero();  ///< tared, as measured [N m]
  double load_N = 0.0;              ///< measured wrist load along gravity
  double desired_grip_N = 0.0;      ///< policy output
  double actuator_N = 0.0;          ///< force the finger actuators apply
  double pad_normal_N[2] = {0.0, 0.0};       ///< measured
  Eigen::Vector2d pad_shear_P[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double ideal_pad_normal_N[2] = {0.0, 0.0};
  Eigen::Vector3d object_p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d hand_p_W = Eigen::Vector3d::Zero();
  double slip_mm = 0.0;
  /// The live scene, for observers that need more than this sample (snapshots); valid only
  /// during the call.
  const engine::PinchScene* scene = nullptr;
};

using TraceSink = std::function<void(const TraceSample&)>;

struct TrialInputs {
  engine::SceneSpec scene;
  TrialProtocol protocol;
  SensorSuite sensors;
  std::uint64_t seed = 0;  ///< the trial's own seed: sensor noise draws
  /// prediction or oracle: the pre-grasp from engine/grasp/pinch_pregrasp.h replaces the
  /// scene's; no pre-grasp ends the trial as no_grasp.
  engine::GraspSource grasp_source = engine::GraspSource::bounding_box;
  engine::GraspPredictionSettings prediction;
  /// Report the grasp time (kGraspTimeKey) as the trial's one measure (a league's column).
  bool grasp_time_measure = false;
};

/// The measure of a league's trials: from the start of the close to the grasp being made (both
/// pads, or every finger, in touch; for a hand policy that closes the hand itself, its grasp
/// made) [s]; NaN if it never was.
inline constexpr const char* kGraspTimeKey = "grasp_time_s";

/// The seed of the prediction's depth-camera noise in trial seed `trial_seed`'s trial, a stream
/// apart from its others.
[[nodiscard]] constexpr std::uint64_t camera_noise_seed(std::uint64_t trial_seed) {
  return engine::splitmix64(trial_seed ^ 0xCA3E7A5EEDULL);
}

/// The metrics of a trial whose grasp stage found no pre-grasp.
[[nodiscard]] engine::TrialMetrics no_grasp_metrics(const std::string& reason);

/// Where a trial's wall time went (for benchmarks).
struct TrialTiming {
  long steps = 0;
  double bullet_s = 0.0;  ///< inside Bullet's stepSimulation
  double loop_s = 0.0;    ///< the whole step loop (Bullet + sensors, policy, metrics)
};

/// Runs the trial. `policy` and `controller` are reset first. `trace`, if set, receives one
/// sample every 1/protocol.trace_rate_Hz. `timing`, if set, receives the loop's wall times.
/// Throws InputError if the scene cannot be built.
[[nodiscard]] engine::TrialMetrics run_pinch_trial(const TrialInputs& inputs,
                                                   policies::GripPolicy& policy,
                                                   policies::GripForceController& controller,
                                                   const TraceSink& trace = {},
                                                   TrialTiming* timing = nullptr);

}  // namespace griplab::experiments
