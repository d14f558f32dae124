#pragma once
// LGC's load-grip coupling policy: the desired grip force is a first-order low-pass filter of
// the wrist load force (load_grip_coupling.txt, Eq. 2), discretized with the bilinear (Tustin)
// transform (Eq. 3).
//
// Control law. With load F_L [N], period h [s], time constant tau [s] and load-grip ratio K_L:
//
//   Eq. 2:   F_GP(s) / F_L(s) = K_L / (tau s + 1)
//   Eq. 3:   x[k] = b (F_L[k] + F_L[k-1]) - a x[k-1],
//            b = K_L h / (h + 2 tau),   a = (h - 2 tau) / (h + 2 tau)
//   output:  F_GP[k] = min(grip_max_N, max(initial_grip_N, x[k]))
//
// x is Eq. 3 exactly, started from rest: x[-1] = 0, F_L[-1] = 0. Its DC gain is
// 2b / (1 + a) = K_L, so a constant load F settles at K_L F; a load ramp of slope s [N/s] is
// tracked with a lag of exactly K_L s tau [N], and when the ramp stops the output keeps rising by
// that amount, 95 % of it within about 3 tau (ln 20 tau) — the "continues to increase for a
// short time" that lets the policy stop an incipient slip (paper §III.C). A drop of the load
// moves x by only b per N and per sample (about 9 % at h = 0.01 s, tau = 0.05 s), so the grip
// does not follow a slip-induced load drop at once, unlike the proportional baseline.
//
// Initial grip (a choice the paper leaves open). The paper closes the hand to 0.5 N before the
// lift. We keep Eq. 3's state at rest and floor the *output* at initial_grip_N, rather than
// initialising the state at the equilibrium for load initial_grip_N / K_L: that equilibrium
// decays towards 0 as soon as the tared load reads 0 (F_GP[0] = initial_grip * 2 tau /
// (h + 2 tau) < initial_grip), letting the fingers open before the lift. With the floor,
//   - F_GP[0] = initial_grip_N for F_L = 0 (and for the negative tared load of a hand pressing
//     the object on the table, Fig. 2),
//   - the output merges into Eq. 3 continuously once x exceeds the initial grip, and after that
//     it is Eq. 3 to the last bit,
//   - the steady state is max(initial_grip, K_L F_L), the same as the proportional baseline
//     (Table II, "reaching a minimum of the initial grip force"), so the two compare fairly.
// The floor and the ceiling act on the output only; x stays linear, so neither winds up.
//
// Validity. K_L, tau, h > 0 and finite; initial grip >= 0; ceiling > 0 (inf = none) and not
// below the initial grip; h < 2 tau, because for h >= 2 tau the bilinear pole -a = (2 tau - h) /
// (2 tau + h) is <= 0 and the output rings (overshoots and alternates) instead of rising.

#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "policies/grip_policy.h"
#include "policies/param_fields.h"

namespace griplab::policies {

/// Parameters of LoadGripFilter; keys are "policy.<field>" in experiment files.
struct LoadGripFilterParams {
  static constexpr std::string_view kKeyPrefix = "policy.";

  double K_L = 1.3;             ///< load-grip ratio [N/N]; paper: 1.3 (human value)
  double tau_s = 0.05;          ///< filter time constant [s]; paper: 0.05 (2.2 tau ~ 100 ms)
  double period_s = 0.01;       ///< policy period h [s]; paper: the 100 Hz load cell
  double initial_grip_N = 0.5;  ///< grip before the load rises, and the floor [N]; paper: 0.5
  double grip_max_N = std::numeric_limits<double>::infinity();  ///< ceiling [N]; inf = none

  /// The one field table: parsing, validation and echoing all read it.
  static constexpr auto fields() {
    using P = LoadGripFilterParams;
    return std::array{
        ParamField<P>{"K_L", &P::K_L, "1", "load-grip ratio: steady grip per unit wrist load",
                      ValidRange::positive()},
        ParamField<P>{"tau_s", &P::tau_s, "s", "time constant of the low-pass filter (Eq. 2)",
                      ValidRange::positive()},
        ParamField<P>{"period_s", &P::period_s, "s", "policy period h of Eq. 3",
                      ValidRange::positive()},
        ParamField<P>{"initial_grip_N", &P::initial_grip_N, "N",
                      "grip before the load rises; floor of the output",
                      ValidRange::non_negative()},
        ParamField<P>{"grip_max_N", &P::grip_max_N, "N", "ceiling of the output (inf: none)",
                      ValidRange::positive_or_infinite()},
    };
  }

  /// Every bad field as "policy.<key> = <value>: must be ..."; empty when valid.
  [[nodiscard]] std::vector<std::string> validate() const;
};

/// Eq. 3's state: what the filter remembers from the previous period.
struct LoadGripFilterState {
  double load_prev_N = 0.0;  ///< F_L[k-1] [N]
  double filter_N = 0.0;     ///< x[k-1], Eq. 3's output before floor and ceiling [N]
};

/// LGC's load-grip coupling filter (Eq. 3 with a floor at the initial grip).
class LoadGripFilter final : public GripPolicy {
 public:
  using Params = LoadGripFilterParams;
  static constexpr std::string_view kName = "load_grip_filter";
  static constexpr std::string_view kDescription =
      "LGC Eq. 3: grip = K_L/(tau s + 1) of the wrist load, bilinear, floored at initial grip";

  /// Throws std::invalid_argument naming every bad parameter.
  explicit LoadGripFilter(const Params& params = {});

  double update(const Observation& observation) override;
  [[nodiscard]] double period_s() const override { return params_.period_s; }
  void reset() override { state_ = {}; }
  [[nodiscard]] std::string_view name() const override { return kName; }

  [[nodiscard]] const Params& params() const { return params_; }
  [[nodiscard]] const LoadGripFilterState& state() const { return state_; }
  /// Eq. 3's input coefficient b = K_L h / (h + 2 tau) [1].
  [[nodiscard]] double input_gain() const { return b_; }
  /// Eq. 3's feedback coefficient a = (h - 2 tau) / (h + 2 tau) [1], in (-1, 0).
  [[nodiscard]] double feedback_coefficient() const { return a_; }

 private:
  Params params_;
  double b_;  ///< cooked from params_ once
  double a_;
  LoadGripFilterState state_;
};

}  // namespace griplab::policies
