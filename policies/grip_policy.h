#pragma once
// The interface every grasp-force policy implements (SPEC §1: a policy sees sensor readings and
// returns commands, so the same code could drive a real robot).
//
// A policy is called once every `period_s()` seconds of simulated time with the latest sensor
// readings and returns the desired grip force F_GP. It never sees the simulation: only the
// Observation value (observation.h); the LGC family reads the wrist load `wrist.load_N`. The
// leaves are small `final` classes (one level of interface) whose state is explicit and whose
// `reset()` returns them to a bit-identical start, so one policy object can run many trials.

#include "policies/observation.h"

#include <string_view>

namespace griplab::policies {

/// A grasp-force policy: readings in, desired grip force F_GP out.
class GripPolicy {
 public:
  virtual ~GripPolicy() = default;

  /// Advances the policy by one period with this period's readings and returns the desired grip
  /// force F_GP [N], >= 0. Precondition: called once every `period_s()` seconds.
  virtual double update(const Observation& observation) = 0;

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
