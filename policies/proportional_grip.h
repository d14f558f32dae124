#pragma once
// The proportional baseline of LGC's Table II: the desired grip is the wrist load times K_L,
// with no filter, floored at the initial grip (load_grip_coupling.txt §V.B: "when wrist force
// decreases so too does the proportional control output (reaching a minimum of the initial grip
// force)").
//
// Control law, with load F_L [N]:
//   F_GP[k] = min(grip_max_N, max(initial_grip_N, K_L F_L[k]))
//
// It is Eq. 2 with tau = 0 and the same floor and ceiling as LoadGripFilter, so the two differ
// only in the filter. It is stateless: `reset()` has nothing to do.

#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "policies/grip_policy.h"
#include "policies/param_fields.h"

namespace griplab::policies {

/// Parameters of ProportionalGrip; keys are "policy.<field>" in experiment files.
struct ProportionalGripParams {
  static constexpr std::string_view kKeyPrefix = "policy.";

  double K_L = 1.3;             ///< load-grip ratio [N/N]; paper: 1.3
  double period_s = 0.01;       ///< policy period [s]; paper: the 100 Hz load cell
  double initial_grip_N = 0.5;  ///< floor of the output [N]; paper: 0.5
  double grip_max_N = std::numeric_limits<double>::infinity();  ///< ceiling [N]; inf = none

  /// The one field table: parsing, validation and echoing all read it.
  static constexpr auto fields() {
    using P = ProportionalGripParams;
    return std::array{
        ParamField<P>{"K_L", &P::K_L, "1", "load-grip ratio: grip per unit wrist load",
                      ValidRange::positive()},
        ParamField<P>{"period_s", &P::period_s, "s", "policy period", ValidRange::positive()},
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

/// Grip proportional to the wrist load (LGC Table II baseline).
class ProportionalGrip final : public GripPolicy {
 public:
  using Params = ProportionalGripParams;
  static constexpr std::string_view kName = "proportional";
  static constexpr std::string_view kDescription =
      "LGC Table II baseline: grip = max(initial grip, K_L * wrist load), no filter";

  /// Throws std::invalid_argument naming every bad parameter.
  explicit ProportionalGrip(const Params& params = {});

  double update(const Observation& observation) override;
  [[nodiscard]] double period_s() const override { return params_.period_s; }
  void reset() override {}  // stateless
  [[nodiscard]] std::string_view name() const override { return kName; }

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace griplab::policies
