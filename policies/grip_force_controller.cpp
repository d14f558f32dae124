#include "policies/grip_force_controller.h"

#include <algorithm>

namespace griplab::policies {

namespace {
template <class Params>
Params validated(const Params& params, std::string_view owner) {
  detail::throw_if_invalid(owner, params.validate());
  return params;
}
}  // namespace

IdealForceSource::IdealForceSource(const Params& params) : params_(validated(params, kName)) {}

double IdealForceSource::update(double desired_grip_N, double /*measured_grip_N*/) {
  return desired_grip_N;
}

std::vector<std::string> PdForceControllerParams::validate() const {
  std::vector<std::string> errors = check_fields(*this);
  const std::string prefix(kKeyPrefix);
  // Jury's test for z^2 - (1 - h (Kp + Kd)) z - h Kd on a stiff contact (see the header).
  if (period_s * Kd_per_s >= 1.0) {
    errors.push_back(prefix + "period_s * " + prefix +
                     "Kd_per_s = " + detail::format_value(period_s * Kd_per_s) +
                     ": must be < 1 for a stable force loop on a stiff contact");
  }
  if (period_s * (Kp_per_s + 2.0 * Kd_per_s) >= 2.0) {
    errors.push_back(prefix + "period_s * (" + prefix + "Kp_per_s + 2 * " + prefix +
                     "Kd_per_s) = " + detail::format_value(period_s * (Kp_per_s + 2.0 * Kd_per_s)) +
                     ": must be < 2 for a stable force loop on a stiff contact");
  }
  if (command_max_N < initial_command_N) {
    errors.push_back(detail::cross_field_error(kKeyPrefix, "command_max_N", command_max_N,
                                               ">=", "initial_command_N", initial_command_N));
  }
  return errors;
}

PdForceController::PdForceController(const Params& params)
    : params_(validated(params, kName)), state_(initial_state()) {}

double PdForceController::update(double desired_grip_N, double measured_grip_N) {
  const double error_N = desired_grip_N - measured_grip_N;
  const double error_prev_N = state_.started ? state_.error_prev_N : error_N;
  const double rate_N_per_s =
      params_.Kp_per_s * error_N + params_.Kd_per_s * (error_N - error_prev_N);
  const double command_N =
      std::clamp(state_.command_N + params_.period_s * rate_N_per_s, 0.0, params_.command_max_N);
  state_ = {command_N, error_N, true};
  return command_N;
}

}  // namespace griplab::policies
