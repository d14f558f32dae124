#pragma once
// The interface every grasp-force policy implements (SPEC §1: a policy sees sensor readings and
// returns commands, so the same code could drive a real robot).
//
// A policy is called once every `period_s()` seconds of simulated time with the latest sensor
// readings and returns the desired grip force F_GP. It never sees the simulation: only the value
// struct below. The leaves are small `final` classes (one level of interface) whose state is
// explicit and whose `reset()` returns them to a bit-identical start, so one policy object can
// run many trials.

#include <string_view>

#include <Eigen/Core>

namespace griplab::policies {

/// The readings a policy sees at one policy period. All forces in N, time in s.
struct GripPolicyInput {
  /// Simulated time of this update [s], 0 at the start of the trial.
  double t_s = 0.0;
  /// Wrist load force F_L [N]: the component of the wrist load-cell force along gravity, tared
  /// at the start of the trial, positive when the hand carries weight (LGC's 1-axis cell).
  double load_N = 0.0;
  /// Mean tactile normal force over the fingers in contact [N], >= 0.
  double measured_grip_N = 0.0;
  /// Full tared wrist force in the load-cell frame S [N] (for policies that use all 3 axes).
  Eigen::Vector3d wrist_force_S = Eigen::Vector3d::Zero();
};

/// A grasp-force policy: readings in, desired grip force F_GP out.
class GripPolicy {
 public:
  virtual ~GripPolicy() = default;

  /// Advances the policy by one period with this period's readings and returns the desired grip
  /// force F_GP [N], >= 0. Precondition: called once every `period_s()` seconds.
  virtual double update(const GripPolicyInput& input) = 0;

  /// The period at which `update` must be called [s], > 0.
  [[nodiscard]] virtual double period_s() const = 0;

  /// Returns the policy to its state before the first `update`, bit for bit.
  virtual void reset() = 0;

  /// The registry name ("load_grip_filter", "proportional", "open_loop", ...).
  [[nodiscard]] virtual std::string_view name() const = 0;

 protected:
  GripPolicy() = default;
  GripPolicy(const GripPolicy&) = default;
  GripPolicy& operator=(const GripPolicy&) = default;
  GripPolicy(GripPolicy&&) = default;
  GripPolicy& operator=(GripPolicy&&) = default;
};

}  // namespace griplab::policies
