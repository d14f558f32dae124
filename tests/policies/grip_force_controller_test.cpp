// Tests policies/grip_force_controller: the ideal force source and LGC's PD force loop in
// closed loop with simple contact models.

#include "policies/grip_force_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace griplab::policies {
namespace {

constexpr double kConvergedN = 1e-9;         ///< |measured - desired| at the end of a run
constexpr double kOvershootRelTol = 1e-12;   ///< allowed overshoot, relative to the step
constexpr int kSettleSamples = 500;          ///< 10 s at 50 Hz: > 20 dominant time constants
constexpr int kRunSamples = 1000;

/// A contact seen by the tactile pad: returns the measured force at sample k given the
/// actuator commands issued so far (commands[j] was applied from sample j to j + 1).
using Contact = std::function<double(const std::vector<double>& commands)>;

/// Stiff contact: the pad reads the force applied over the last period, u[k-1].
double stiff(const std::vector<double>& u) { return u.empty() ? 0.0 : u.back(); }

/// Stiff contact seen one sample late: u[k-2].
double delayed(const std::vector<double>& u) { return u.size() < 2 ? 0.0 : u[u.size() - 2]; }

/// Compliant contact / pad dynamics: a first-order lag of time constant one tactile period.
Contact low_passed_one_period() {
  const double c = std::exp(-1.0);  // exp(-h / tau_c) with tau_c = h
  auto state = std::make_shared<double>(0.0);
  return [c, state](const std::vector<double>& u) {
    if (!u.empty()) *state = c * *state + (1.0 - c) * u.back();
    return *state;
  };
}

struct Trace {
  std::vector<double> measured_N;
  std::vector<double> command_N;
};

/// Closes the loop: at each sample the pad reads the contact, the controller answers.
Trace close_loop(GripForceController& controller, const Contact& contact,
                 const std::function<double(int)>& desired_N, int samples) {
  Trace trace;
  for (int k = 0; k < samples; ++k) {
    const double measured = contact(trace.command_N);
    trace.measured_N.push_back(measured);
    trace.command_N.push_back(controller.update(desired_N(k), measured));
  }
  return trace;
}

TEST(IdealForceSourceTest, CommandIsDesiredGrip) {
  IdealForceSource source;
  EXPECT_EQ(source.name(), "ideal");
  EXPECT_EQ(source.period_s(), 0.01);
  for (const double desired : {0.0, 0.5, 1.53, 7.0}) {
    EXPECT_EQ(source.update(desired, 0.0), desired);
    EXPECT_EQ(source.update(desired, 3.0 * desired + 1.0), desired);
  }
}

TEST(PdForceControllerTest, DefaultsAreThePapers) {
  const PdForceController pd;
  EXPECT_EQ(pd.name(), "pd");
  EXPECT_EQ(pd.params().Kp_per_s, 3.0);
  EXPECT_EQ(pd.params().Kd_per_s, 5.0);
  EXPECT_EQ(pd.period_s(), 1.0 / 50.0);
}

TEST(PdForceControllerTest, OneStepIsTheVelocityFormPd) {
  PdForceController pd;
  const double h = pd.period_s();
  // First sample: e[-1] = e[0], no derivative kick.
  const double u0 = pd.update(1.0, 0.0);
  EXPECT_DOUBLE_EQ(u0, h * 3.0 * 1.0);
  // Then du/dt = Kp e + Kd (e[k] - e[k-1]), with the per-sample error change.
  const double u1 = pd.update(1.0, 0.5);
  EXPECT_DOUBLE_EQ(u1, u0 + h * (3.0 * 0.5 + 5.0 * (0.5 - 1.0)));
}

/// The PD with the paper's gains at 50 Hz converges to the desired force with no steady-state
/// error and no overshoot on each contact model.
void expect_converges_without_overshoot(const Contact& contact, const char* what) {
  PdForceController pd;
  const double step_N = 2.0;
  const auto trace = close_loop(pd, contact, [&](int) { return step_N; }, kRunSamples);
  double peak = 0.0;
  for (int k = 0; k < kRunSamples; ++k) {
    const double m = trace.measured_N[static_cast<std::size_t>(k)];
    peak = std::max(peak, m);
    if (k >= kSettleSamples) {
      ASSERT_NEAR(m, step_N, kConvergedN) << what << ", k = " << k;
    }
    ASSERT_GE(trace.command_N[static_cast<std::size_t>(k)], 0.0);
  }
  EXPECT_LE(peak, step_N * (1.0 + kOvershootRelTol)) << what;
  EXPECT_NEAR(trace.measured_N.back(), step_N, kConvergedN) << what;
}

TEST(PdForceControllerTest, ConvergesOnStiffContactWithoutOvershoot) {
  expect_converges_without_overshoot(stiff, "stiff");
}

TEST(PdForceControllerTest, ConvergesOnLowPassedContactWithoutOvershoot) {
  expect_converges_without_overshoot(low_passed_one_period(), "low-passed");
}

TEST(PdForceControllerTest, ConvergesOnDelayedContactWithoutOvershoot) {
  expect_converges_without_overshoot(delayed, "delayed one sample");
}

// On a stiff contact the error obeys v[k] = (1 - h (Kp + Kd)) v[k-1] + h Kd v[k-2]; once the
// negative pole's mode has died out it shrinks by the dominant pole every sample.
TEST(PdForceControllerTest, StiffContactErrorDecaysWithTheDominantPole) {
  PdForceController pd;
  const double h = pd.period_s();
  const double a1 = 1.0 - h * (3.0 + 5.0);
  const double dominant = 0.5 * (a1 + std::sqrt(a1 * a1 + 4.0 * h * 5.0));  // 0.9457
  const double step_N = 1.0;
  const auto trace = close_loop(pd, stiff, [&](int) { return step_N; }, 200);
  constexpr double kPoleTol = 1e-9;
  const std::size_t k = 100;
  const double ratio = (trace.measured_N[k + 1] - step_N) / (trace.measured_N[k] - step_N);
  EXPECT_NEAR(ratio, dominant, kPoleTol);
  EXPECT_NEAR(-h / std::log(dominant), 0.36, 0.005);  // dominant time constant [s]
}

TEST(PdForceControllerTest, FollowsStepsUpAndDownWithoutOvershoot) {
  PdForceController pd;
  auto desired = [](int k) { return k < kRunSamples ? 3.0 : 1.0; };
  const auto trace = close_loop(pd, stiff, desired, 2 * kRunSamples);
  for (std::size_t k = kRunSamples; k < trace.measured_N.size(); ++k) {
    ASSERT_GE(trace.measured_N[k], 1.0 - kOvershootRelTol * 2.0) << "k = " << k;
  }
  EXPECT_NEAR(trace.measured_N.back(), 1.0, kConvergedN);
}

TEST(PdForceControllerTest, CommandStaysInActuatorRange) {
  PdForceControllerParams params;
  params.command_max_N = 1.5;
  PdForceController pd(params);
  // Desired beyond the actuator: the command saturates at its limit and stays there.
  const auto high = close_loop(pd, stiff, [](int) { return 4.0; }, 300);
  for (const double u : high.command_N) ASSERT_LE(u, params.command_max_N);
  EXPECT_EQ(high.command_N.back(), params.command_max_N);
  // Something else presses the object on the pad with 1 N more than the finger: the desired
  // 0.5 N can't be reached by pulling, so the command stops at 0 (the finger only pushes).
  pd.reset();
  auto pressed = [](const std::vector<double>& u) { return stiff(u) + 1.0; };
  const auto low = close_loop(pd, pressed, [](int) { return 0.5; }, 300);
  for (const double u : low.command_N) ASSERT_GE(u, 0.0);
  EXPECT_EQ(low.command_N.back(), 0.0);
}

TEST(PdForceControllerTest, ResetIsBitIdentical) {
  PdForceControllerParams params;
  params.initial_command_N = 0.25;
  PdForceController pd(params);
  auto desired = [](int k) { return 0.5 + 0.01 * k; };
  const auto first = close_loop(pd, stiff, desired, 300);
  pd.reset();
  EXPECT_EQ(pd.state().command_N, 0.25);
  EXPECT_FALSE(pd.state().started);
  const auto second = close_loop(pd, stiff, desired, 300);
  EXPECT_EQ(first.command_N, second.command_N);
  EXPECT_EQ(first.measured_N, second.measured_N);
}

std::string construction_error(const PdForceControllerParams& params) {
  try {
    const PdForceController pd(params);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(PdForceControllerTest, RejectsInvalidParametersNamingKey) {
  PdForceControllerParams p;
  p.Kp_per_s = 0.0;
  EXPECT_NE(construction_error(p).find("force_controller.Kp_per_s = 0: must be > 0"),
            std::string::npos);
  p = {};
  p.Kd_per_s = -1.0;
  EXPECT_NE(construction_error(p).find("force_controller.Kd_per_s = -1: must be >= 0"),
            std::string::npos);
  p = {};
  p.period_s = 0.0;
  EXPECT_NE(construction_error(p).find("force_controller.period_s = 0: must be > 0"),
            std::string::npos);
  p = {};
  p.command_max_N = 0.0;
  EXPECT_NE(construction_error(p).find("force_controller.command_max_N = 0: must be > 0"),
            std::string::npos);
  p = {};
  p.initial_command_N = 2.0;
  p.command_max_N = 1.0;
  EXPECT_NE(construction_error(p).find("force_controller.command_max_N = 1: must be >= "
                                       "force_controller.initial_command_N = 2"),
            std::string::npos);
}

// The paper's gains read as dimensionless per-sample gains (h = 1 in our form) give the poles
// 0.65 and -7.65: rejected. At 50 Hz they are stable.
TEST(PdForceControllerTest, RejectsGainsUnstableOnStiffContact) {
  PdForceControllerParams p;
  p.period_s = 1.0;
  const std::string message = construction_error(p);
  EXPECT_NE(message.find("force_controller.period_s * force_controller.Kd_per_s = 5: must be < 1"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("= 13: must be < 2"), std::string::npos) << message;
  p.period_s = 0.15;  // h Kd = 0.75 < 1 but h (Kp + 2 Kd) = 1.95 < 2: stable, barely
  EXPECT_TRUE(p.validate().empty());
  p.period_s = 0.16;  // h (Kp + 2 Kd) = 2.08
  EXPECT_FALSE(p.validate().empty());
  EXPECT_TRUE(PdForceControllerParams{}.validate().empty());
}

}  // namespace
}  // namespace griplab::policies

namespace griplab::policies {
namespace {

// Bumpless transfer: after start(u0) the loop continues from u0, so a contact already at the
// desired force sees no change of the actuator command.
TEST(PdForceControllerStart, ContinuesFromTheGivenCommand) {
  PdForceController pd;
  pd.start(0.8);
  EXPECT_EQ(pd.update(0.8, 0.8), 0.8);
  EXPECT_EQ(pd.state().command_N, 0.8);
  pd.reset();
  EXPECT_EQ(pd.state().command_N, PdForceControllerParams{}.initial_command_N);
}

}  // namespace
}  // namespace griplab::policies
