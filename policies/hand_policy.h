#pragma once
// The interface of a policy that commands an articulated hand's joints (TacDexGrasp, the
// tactile synergy controller), beside GripPolicy's one grip force for a parallel jaw.
//
// It reads a HandObservation: the sensors' readings (observation.h) plus what the hand's own
// model gives at the measured joint positions, as a real hand's driver would: the joint
// positions and, per tactile sensor, the 3 x n Jacobian of the sensor's origin. It returns joint
// position commands for the hand's position servos.

#include "policies/grasp_synergy.h"
#include "policies/observation.h"

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <string_view>
#include <vector>

namespace griplab::policies {

struct HandObservation {
  Observation sensors;  ///< tactile in the hand's sensor order, and the wrist
  Eigen::VectorXd q;    ///< measured joint positions, the hand's joint order [rad]
  /// Per tactile sensor: d p_sensor / d q at the sensor's origin, world axes [m/rad].
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> J_W;
  /// The hand's acceleration, world axes, from the arm's trajectory [m/s^2].
  Eigen::Vector3d hand_acceleration_W = Eigen::Vector3d::Zero();
  /// The arm has begun to lift what the hand holds (the task's sequencer knows; lift,
  /// transport, hold, place and release of experiments/hand_trial.h).
  bool carrying = false;
};

/// What a policy believes about the grasp, for traces; NaN where it keeps no such estimate.
struct GraspEstimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double mu = kNaN;  ///< friction coefficient [1]
  /// The load the fingers must carry, world axes [N] (TacDexGrasp's G).
  Eigen::Vector3d load_W = Eigen::Vector3d::Constant(kNaN);
  // A grasp-size controller's state (tactile_synergy.h).
  double grasp_size_m = kNaN;   ///< commanded thumb-index fingertip distance [m]
  double normal_low_N = kNaN;   ///< the band's low threshold f_n^low [N]
  double normal_high_N = kNaN;  ///< the band's high threshold f_n^high [N]
  double normal_N = kNaN;       ///< the mean normal force it regulates [N]
  double tangential_N = kNaN;   ///< the tangential load per finger it reads [N]
};

/// Where a policy is in its grasp. The trial protocol (experiments/hand_trial.h) reads it: a
/// policy that closes the hand itself ends the close phase when it reports `grasping`, and the
/// arm stops lowering when it reports `releasing`.
enum class HandPolicyStage { closing, grasping, releasing };

/// What a hand policy is built for.
struct HandPolicyContext {
  int joints = 0;   ///< the hand's joints
  int sensors = 0;  ///< its tactile sensors
  /// The grasp type's size -> posture map, for policies that command a grasp size; null when
  /// the trial names no grasp synergy.
  std::shared_ptr<const GraspSynergy> synergy;
};

class HandPolicy {
 public:
  virtual ~HandPolicy() = default;

  /// Bumpless start: the hand's servos are at `q_command` while the joints are at `q`.
  virtual void start(const Eigen::VectorXd& q, const Eigen::VectorXd& q_command) = 0;
  /// One period: joint position commands [rad]. Precondition: called every period_s().
  virtual const Eigen::VectorXd& update(const HandObservation& observation) = 0;
  [[nodiscard]] virtual double period_s() const = 0;
  /// Per tactile sensor, the force the last update asked that finger to exert on the object,
  /// world axes [N]; zero for fingers it did not command.
  [[nodiscard]] virtual const std::vector<Eigen::Vector3d>& target_forces_W() const = 0;
  /// The estimates behind the last update's targets; NaN before the first update.
  [[nodiscard]] virtual GraspEstimate estimate() const { return {}; }
  /// True when the policy closes the hand itself from the pre-grasp (it then runs from the
  /// protocol's close phase on); false when the protocol closes the fingers and the policy
  /// takes over at the lift (TacDexGrasp's Algorithm 1).
  [[nodiscard]] virtual bool closes_hand() const { return false; }
  [[nodiscard]] virtual HandPolicyStage stage() const { return HandPolicyStage::grasping; }
  /// Returns the policy to its state before `start`, bit for bit.
  virtual void reset() = 0;
  [[nodiscard]] virtual std::string_view name() const = 0;

 protected:
  HandPolicy() = default;
  HandPolicy(const HandPolicy&) = default;
  HandPolicy& operator=(const HandPolicy&) = default;
  HandPolicy(HandPolicy&&) = default;
  HandPolicy& operator=(HandPolicy&&) = default;
};

}  // namespace griplab::policies
