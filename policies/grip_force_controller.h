#pragma once
// Finger force loops: turn the desired grip F_GP chosen by a GripPolicy into the force command
// of a finger actuator, given the measured tactile normal force (the paper separates the two:
// "the choice of grip force is often a distinct problem from the actual control of those
// forces", load_grip_coupling.txt §I).
//
// The actuator is a force source: the engine applies the command [N] to the finger, and on a
// contact the tactile pad reads that force back, possibly low-passed or a sample late.
//
// IdealForceSource: command = F_GP. Isolates the policy from the force loop.
//
// PdForceController: LGC's PD on the measured force (§IV: "a PD controller was used to
// actuate the fingers based on the desired grip force", K_P = 3, K_d = 5, tactile pads at
// 50 Hz). The paper does not say what the PD outputs. We let it set the *rate* of the actuator
// force command (velocity form), evaluated once per tactile sample of period h:
//
//   e[k]  = F_GP[k] - F_meas[k]                                         [N]
//   du/dt = Kp e[k] + Kd (e[k] - e[k-1])                                [N/s]
//   u[k]  = clamp(u[k-1] + h (Kp e[k] + Kd (e[k] - e[k-1])), 0, command_max_N)
//
// Units: Kp [1/s] is the command rate per N of force error; Kd [1/s] is the command rate per N
// of error change over one tactile sample (the derivative is the per-sample difference of the
// error, as a sampled PD computes it; the gains therefore belong to the 50 Hz rate).
// e[-1] = e[0]: no derivative kick on the first sample.
//
// Why this form.
//  - No steady-state error on any contact: u stops changing only when Kp e = 0 (the loop is
//    type 1: in positional form it is a PI, u = u0 + h Kp sum(e) + h Kd (e[k] - e[0])).
//  - Stable at 50 Hz with Kp = 3, Kd = 5. On a stiff contact the pad reads the force applied
//    over the last period, F_meas[k] = u[k-1]; with v = u - F_GP,
//        v[k] = (1 - h (Kp + Kd)) v[k-1] + h Kd v[k-2],
//    whose poles solve z^2 - (1 - h (Kp + Kd)) z - h Kd = 0. Jury's test: stable iff
//    h Kd < 1 and h (Kp + 2 Kd) < 2 (checked by validate()). At h = 0.02 s the poles are
//    0.9457 and -0.1057: the negative pole's mode is small and gone within a few samples, and
//    the step response is monotone (no overshoot; tests/policies check it on a stiff, a
//    low-passed and a one-sample-delayed contact). Dominant time constant
//    -h / ln(0.9457) = 0.36 s (continuous limit (1 + h Kd) / Kp = 0.37 s): the force loop is
//    about 7 times slower than the LGC filter (tau = 0.05 s).
//  - Reading Kp, Kd as dimensionless gains on N per sample (u[k] = u[k-1] + Kp e + Kd de)
//    would be unstable: the poles of z^2 + (Kp + Kd - 1) z - Kd are 0.65 and -7.65 (their
//    product is -Kd, and |Kd| = 5 > 1). So the paper's gains must carry its actuator's units;
//    per second is the reading that makes them a stable force loop at its sample rate.
//  - The clamp is the actuator's range (a finger only pushes); in velocity form clamping the
//    command is also the anti-windup.

#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "policies/param_fields.h"

namespace griplab::policies {

/// A finger force loop: desired grip and measured force in, actuator force command out.
class GripForceController {
 public:
  virtual ~GripForceController() = default;

  /// Advances the loop by one period and returns the actuator force command [N], >= 0, from
  /// the desired grip F_GP [N] and the measured tactile normal force [N].
  /// Precondition: called once every `period_s()` seconds.
  virtual double update(double desired_grip_N, double measured_grip_N) = 0;

  /// The period at which `update` must be called [s], > 0.
  [[nodiscard]] virtual double period_s() const = 0;

  /// Returns the loop to its state before the first `update`, bit for bit.
  /// Bumpless transfer: continue from actuator command `command_N` (e.g. the force the
  /// closing motor was limited to when the fingers touched) instead of the initial state.
  virtual void start(double command_N) = 0;

  virtual void reset() = 0;

  /// The registry name ("ideal", "pd").
  [[nodiscard]] virtual std::string_view name() const = 0;

 protected:
  GripForceController() = default;
  GripForceController(const GripForceController&) = default;
  GripForceController& operator=(const GripForceController&) = default;
  GripForceController(GripForceController&&) = default;
  GripForceController& operator=(GripForceController&&) = default;
};

/// Parameters of IdealForceSource; keys are "force_controller.<field>".
struct IdealForceSourceParams {
  static constexpr std::string_view kKeyPrefix = "force_controller.";

  double period_s = 0.01;  ///< how often the command is updated [s]; default: the policy period

  /// The one field table: parsing, validation and echoing all read it.
  static constexpr auto fields() {
    using P = IdealForceSourceParams;
    return std::array{
        ParamField<P>{"period_s", &P::period_s, "s", "command update period",
                      ValidRange::positive()},
    };
  }

  [[nodiscard]] std::vector<std::string> validate() const { return check_fields(*this); }
};

/// The actuator produces the desired grip exactly: command = F_GP. Stateless.
class IdealForceSource final : public GripForceController {
 public:
  using Params = IdealForceSourceParams;
  static constexpr std::string_view kName = "ideal";
  static constexpr std::string_view kDescription =
      "ideal force source: actuator force = desired grip, measured force ignored";

  /// Throws std::invalid_argument naming every bad parameter.
  explicit IdealForceSource(const Params& params = {});

  double update(double desired_grip_N, double measured_grip_N) override;
  [[nodiscard]] double period_s() const override { return params_.period_s; }
  void start(double /*command_N*/) override {}  // stateless
  void reset() override {}  // stateless
  [[nodiscard]] std::string_view name() const override { return kName; }

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
};

/// Parameters of PdForceController; keys are "force_controller.<field>".
struct PdForceControllerParams {
  static constexpr std::string_view kKeyPrefix = "force_controller.";

  double Kp_per_s = 3.0;   ///< command rate per N of error [1/s]; paper: K_P = 3
  double Kd_per_s = 5.0;   ///< command rate per N of error change per sample [1/s]; paper: 5
  double period_s = 0.02;  ///< tactile sample period h [s]; paper: 50 Hz
  double initial_command_N = 0.0;  ///< actuator command before the first update [N]
  double command_max_N = std::numeric_limits<double>::infinity();  ///< actuator limit [N]

  /// The one field table: parsing, validation and echoing all read it.
  static constexpr auto fields() {
    using P = PdForceControllerParams;
    return std::array{
        ParamField<P>{"Kp_per_s", &P::Kp_per_s, "1/s", "command rate per N of force error",
                      ValidRange::positive()},
        ParamField<P>{"Kd_per_s", &P::Kd_per_s, "1/s",
                      "command rate per N of force-error change over one sample",
                      ValidRange::non_negative()},
        ParamField<P>{"period_s", &P::period_s, "s", "tactile sample period h",
                      ValidRange::positive()},
        ParamField<P>{"initial_command_N", &P::initial_command_N, "N",
                      "actuator force command before the first update", ValidRange::non_negative()},
        ParamField<P>{"command_max_N", &P::command_max_N, "N",
                      "largest actuator force command (inf: none)",
                      ValidRange::positive_or_infinite()},
    };
  }

  /// Every bad field, plus the stiff-contact stability conditions h Kd < 1 and
  /// h (Kp + 2 Kd) < 2; empty when valid.
  [[nodiscard]] std::vector<std::string> validate() const;
};

/// The PD force loop's state.
struct PdForceControllerState {
  double command_N = 0.0;     ///< u[k-1], the actuator force command [N]
  double error_prev_N = 0.0;  ///< e[k-1] [N]; meaningless until `started`
  bool started = false;       ///< false until the first update (then e[-1] = e[0])
};

/// LGC's PD force loop, in velocity form (see the header comment).
class PdForceController final : public GripForceController {
 public:
  using Params = PdForceControllerParams;
  static constexpr std::string_view kName = "pd";
  static constexpr std::string_view kDescription =
      "LGC's PD on tactile force error, velocity form: du/dt = Kp e + Kd de (per sample)";

  /// Throws std::invalid_argument naming every bad parameter.
  explicit PdForceController(const Params& params = {});

  double update(double desired_grip_N, double measured_grip_N) override;
  [[nodiscard]] double period_s() const override { return params_.period_s; }
  void start(double command_N) override { state_ = {command_N, 0.0, false}; }
  void reset() override { state_ = initial_state(); }
  [[nodiscard]] std::string_view name() const override { return kName; }

  [[nodiscard]] const Params& params() const { return params_; }
  [[nodiscard]] const PdForceControllerState& state() const { return state_; }

 private:
  [[nodiscard]] PdForceControllerState initial_state() const {
    return {params_.initial_command_N, 0.0, false};
  }

  Params params_;
  PdForceControllerState state_;
};

}  // namespace griplab::policies
