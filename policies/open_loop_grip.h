#pragma once
// The open-loop baseline: a constant desired grip, whatever the load (load_grip_coupling.txt:
// the insufficient constant grip of Fig. 4 "without load-grip coupling", and the constant grip
// "at approximately the final value" of the cup-filling comparison, Fig. 5).
//
// Control law:
//   F_GP[k] = grip_N
//
// Stateless: `reset()` has nothing to do.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "policies/grip_policy.h"
#include "policies/param_fields.h"

namespace griplab::policies {

/// Parameters of OpenLoopGrip; keys are "policy.<field>" in experiment files.
struct OpenLoopGripParams {
  static constexpr std::string_view kKeyPrefix = "policy.";

  double grip_N = 0.5;     ///< constant desired grip [N]; default: LGC's closing grip
  double period_s = 0.01;  ///< policy period [s]

  /// The one field table: parsing, validation and echoing all read it.
  static constexpr auto fields() {
    using P = OpenLoopGripParams;
    return std::array{
        ParamField<P>{"grip_N", &P::grip_N, "N", "constant desired grip",
                      ValidRange::non_negative()},
        ParamField<P>{"period_s", &P::period_s, "s", "policy period", ValidRange::positive()},
    };
  }

  /// Every bad field as "policy.<key> = <value>: must be ..."; empty when valid.
  [[nodiscard]] std::vector<std::string> validate() const { return check_fields(*this); }
};

/// Constant grip (open loop).
class OpenLoopGrip final : public GripPolicy {
 public:
  using Params = OpenLoopGripParams;
  static constexpr std::string_view kName = "open_loop";
  static constexpr std::string_view kDescription =
      "open loop: constant grip grip_N, whatever the load";

  /// Throws std::invalid_argument naming every bad parameter.
  explicit OpenLoopGrip(const Params& params = {});

  double update(const Observation& observation) override;
  [[nodiscard]] double period_s() const override { return params_.period_s; }
  void reset() override {}  // stateless
  [[nodiscard]] std::string_view name() const override { return kName; }

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace griplab::policies
