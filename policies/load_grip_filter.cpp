#include "policies/load_grip_filter.h"

#include <sstream>
#include <string>

#include <algorithm>

namespace griplab::policies {

std::vector<std::string> LoadGripFilterParams::validate() const {
  std::vector<std::string> errors = check_fields(*this);
  if (tau_s > 0.0 && period_s >= 2.0 * tau_s) {
    errors.push_back(
        detail::cross_field_error(kKeyPrefix, "period_s", period_s, "<", "2 * tau_s", 2.0 * tau_s) +
        " (else Eq. 3's pole is <= 0 and the grip rings)");
  }
  // Eq. 3's coefficients have 2 tau + h in a denominator: past ~1e300 s it overflows and the
  // filter computes NaN. A time constant beyond a day is no filter a trial can show anyway.
  constexpr double kLongestTau_s = 86400.0;
  if (tau_s > kLongestTau_s) {
    std::ostringstream os;
    os << kKeyPrefix << "tau_s = " << tau_s << ": must be at most 86400 s (a day)";
    errors.push_back(os.str());
  }
  if (grip_max_N < initial_grip_N) {
    errors.push_back(detail::cross_field_error(kKeyPrefix, "grip_max_N", grip_max_N,
                                               ">=", "initial_grip_N", initial_grip_N));
  }
  return errors;
}

namespace {
LoadGripFilterParams validated(const LoadGripFilterParams& params) {
  detail::throw_if_invalid(LoadGripFilter::kName, params.validate());
  return params;
}
}  // namespace

LoadGripFilter::LoadGripFilter(const Params& params)
    : params_(validated(params)),
      b_(params_.K_L * params_.period_s / (params_.period_s + 2.0 * params_.tau_s)),
      a_((params_.period_s - 2.0 * params_.tau_s) / (params_.period_s + 2.0 * params_.tau_s)) {}

double LoadGripFilter::update(const Observation& observation) {
  const double filter_N = b_ * (observation.wrist.load_N + state_.load_prev_N) - a_ * state_.filter_N;
  state_ = {observation.wrist.load_N, filter_N};
  return std::clamp(filter_N, params_.initial_grip_N, params_.grip_max_N);
}

}  // namespace griplab::policies
