// The measurement behind the servo method of articulated_hand.h: one joint of inertia I (a
// link spinning about a vertical axis through its centre of mass, so gravity gives no torque)
// steps from q = 0 to q* under the PD law at dt = 1 ms with the LEAP's gains.
//
// Closed forms, e = q - q*, v = qd, a = kp dt^2 / I, b = kd dt / I:
//   explicit (addJointTorque from the start-of-step state, symplectic Euler):
//     v' = v - (dt/I) (kp e + kd v),  e' = e + dt v'; stable iff b < 2 and a + 2 b < 4.
//   implicit (the soft constraint row, backward Euler in the velocity):
//     v' = (v - (dt/I) kp e) / (1 + a + b),  e' = e + dt v'; stable for every I > 0.
// Bullet must reproduce both recurrences, and the explicit one must diverge exactly where
// the bound says.

#include "engine/robot/articulated_hand.h"

#include "engine/robot/multibody_world.h"
#include "tests/engine/robot_test_urdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace griplab::engine {
namespace {

constexpr double kDt = 1e-3;
constexpr double kKp = 3.0;      // N m/rad, LEAP
constexpr double kKd = 0.01;     // N m s/rad, LEAP
constexpr double kTarget = 0.1;  // rad
// Bullet against the closed-form recurrence (the arm's rows and the joint's are solved
// together by Gauss-Seidel; the residual is far below this).
constexpr double kRecurrenceTolerance_rad = 1e-9;

struct Step {
  double e;
  double v;
};

Step explicit_step(Step s, double I) {
  const double v = s.v - kDt / I * (kKp * s.e + kKd * s.v);
  return {s.e + kDt * v, v};
}

Step implicit_step(Step s, double I) {
  const double v = (s.v - kDt / I * kKp * s.e) / (1.0 + (kKp * kDt * kDt + kKd * kDt) / I);
  return {s.e + kDt * v, v};
}

bool explicit_bound_holds(double I) {
  const double a = kKp * kDt * kDt / I;
  const double b = kKd * kDt / I;
  return b < 2.0 && a + 2.0 * b < 4.0;
}

/// A palm with one link of inertia I about z on a revolute joint through its centre of mass;
/// the effort limit is far above the PD torques, so the law is linear.
struct SpinningJoint {
  RobotDescription robot;
  MultibodyWorld world;
  ArticulatedHand hand;

  SpinningJoint(double I, ServoMethod method)
      : robot(test::load_urdf_text(
            "spin.urdf",
            test::robot_xml(
                test::link_xml("palm", 0.5, Eigen::Vector3d::Zero(),
                               Eigen::Vector3d(4e-4, 4e-4, 6e-4)) +
                test::link_xml("rotor", 0.01, Eigen::Vector3d::Zero(), Eigen::Vector3d(I, I, I)) +
                test::joint_xml("spin", "continuous", "palm", "rotor", Eigen::Vector3d(0, 0, 0.02),
                                Eigen::Vector3d::UnitZ(), /*effort_Nm=*/1e3)))),
        world(WorldSettings{}),
        hand(world, robot, settings(method)) {
    hand.set_joint_targets(Eigen::VectorXd::Constant(1, kTarget));
  }

  static HandSettings settings(ServoMethod method) {
    HandSettings s;
    s.T_W_B.translation() = Eigen::Vector3d(0, 0, 0.5);
    s.gains = {kKp, kKd};
    s.servo_method = method;
    return s;
  }

  Step state() const {
    const JointReadings r = hand.joints();
    return {r.q[0] - kTarget, r.qdot[0]};
  }
};

TEST(ServoStabilityTest, BulletFollowsTheClosedFormRecurrences) {
  for (const double I : {2e-5, 1e-5}) {
    for (const ServoMethod method :
         {ServoMethod::explicit_torque, ServoMethod::implicit_constraint}) {
      SpinningJoint joint(I, method);
      joint.hand.set_flange_target(joint.hand.wrist_pose_W());
      Step expected{-kTarget, 0.0};
      for (int k = 0; k < 300; ++k) {
        joint.world.step();
        expected = method == ServoMethod::explicit_torque ? explicit_step(expected, I)
                                                          : implicit_step(expected, I);
        ASSERT_NEAR(joint.state().e, expected.e, kRecurrenceTolerance_rad)
            << "I = " << I << ", step " << k << ", method " << static_cast<int>(method);
      }
    }
  }
}

TEST(ServoStabilityTest, ExplicitDivergesBelowTheBoundImplicitNever) {
  // The bound for the LEAP gains lies at I = 5.75e-6 kg m^2 (a + 2 b = 4); the LEAP's joints
  // have effective inertias 1/(M^-1)_jj from 2.5e-6 (DIP) to 3.9e-4 kg m^2 (thumb CMC).
  for (const double I : {1e-4, 2e-5, 1e-5, 3e-6, 1e-6, 1e-7}) {
    for (const ServoMethod method :
         {ServoMethod::explicit_torque, ServoMethod::implicit_constraint}) {
      SpinningJoint joint(I, method);
      joint.hand.set_flange_target(joint.hand.wrist_pose_W());
      double late_error = 0.0;
      for (int k = 0; k < 2000; ++k) {
        joint.world.step();
        const double e = std::abs(joint.state().e);
        if (!std::isfinite(e) || e > 10.0) {
          late_error = e;
          break;
        }
        if (k >= 1500) late_error = std::max(late_error, e);
      }
      const bool stable = std::isfinite(late_error) && late_error < 1e-3 * kTarget;
      const bool expected = method == ServoMethod::implicit_constraint || explicit_bound_holds(I);
      EXPECT_EQ(stable, expected) << "I = " << I << " kg m^2, method "
                                  << (method == ServoMethod::explicit_torque ? "explicit"
                                                                             : "implicit")
                                  << ", late |e| = " << late_error;
      std::cout << "I = " << I << " kg m^2, kd dt / I = " << kKd * kDt / I << ": "
                << (method == ServoMethod::explicit_torque ? "explicit" : "implicit")
                << (stable ? " settles" : " diverges") << " (late |e| = " << late_error
                << " rad)\n";
    }
  }
}

}  // namespace
}  // namespace griplab::engine
