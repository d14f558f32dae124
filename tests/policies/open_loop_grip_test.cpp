// Tests policies/open_loop_grip: the constant-grip baseline.

#include "policies/open_loop_grip.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace griplab::policies {
namespace {

TEST(OpenLoopGripTest, ReturnsConstantGripWhateverTheReadings) {
  OpenLoopGripParams params;
  params.grip_N = 2.0;
  OpenLoopGrip policy(params);
  EXPECT_EQ(policy.name(), "open_loop");
  EXPECT_EQ(policy.period_s(), params.period_s);
  for (const double load_N : {-1.0, 0.0, 0.5, 3.0, 100.0}) {
    Observation input;
    input.wrist.load_N = load_N;
    input.tactile.assign(2, TactileObservation{.normal_N = 0.5 * load_N});
    input.wrist.f_S = Eigen::Vector3d(load_N, -load_N, 2.0 * load_N);
    EXPECT_EQ(policy.update(input), 2.0);
  }
  policy.reset();
  EXPECT_EQ(policy.update(Observation{}), 2.0);
}

TEST(OpenLoopGripTest, DefaultIsThePapersClosingGrip) {
  OpenLoopGrip policy;
  EXPECT_EQ(policy.update(Observation{}), 0.5);
}

TEST(OpenLoopGripTest, RejectsInvalidParametersNamingKey) {
  auto message = [](const OpenLoopGripParams& params) -> std::string {
    try {
      const OpenLoopGrip policy(params);
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "";
  };
  OpenLoopGripParams p;
  p.grip_N = -2.0;
  EXPECT_NE(message(p).find("policy.grip_N = -2: must be >= 0"), std::string::npos);
  p = {};
  p.grip_N = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(p).find("policy.grip_N = inf: must be finite and >= 0"), std::string::npos);
  p = {};
  p.period_s = 0.0;
  EXPECT_NE(message(p).find("policy.period_s = 0: must be > 0"), std::string::npos);
}

}  // namespace
}  // namespace griplab::policies
