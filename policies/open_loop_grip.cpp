#include "policies/open_loop_grip.h"

namespace griplab::policies {

namespace {
OpenLoopGripParams validated(const OpenLoopGripParams& params) {
  detail::throw_if_invalid(OpenLoopGrip::kName, params.validate());
  return params;
}
}  // namespace

OpenLoopGrip::OpenLoopGrip(const Params& params) : params_(validated(params)) {}

double OpenLoopGrip::update(const Observation& /*observation*/) { return params_.grip_N; }

}  // namespace griplab::policies
