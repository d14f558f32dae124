#include "policies/proportional_grip.h"

#include <algorithm>

namespace griplab::policies {

std::vector<std::string> ProportionalGripParams::validate() const {
  std::vector<std::string> errors = check_fields(*this);
  if (grip_max_N < initial_grip_N) {
    errors.push_back(detail::cross_field_error(kKeyPrefix, "grip_max_N", grip_max_N,
                                               ">=", "initial_grip_N", initial_grip_N));
  }
  return errors;
}

namespace {
ProportionalGripParams validated(const ProportionalGripParams& params) {
  detail::throw_if_invalid(ProportionalGrip::kName, params.validate());
  return params;
}
}  // namespace

ProportionalGrip::ProportionalGrip(const Params& params) : params_(validated(params)) {}

double ProportionalGrip::update(const Observation& observation) {
  return std::clamp(params_.K_L * observation.wrist.load_N, params_.initial_grip_N, params_.grip_max_N);
}

}  // namespace griplab::policies
