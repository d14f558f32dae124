// The arm's timed waypoints (experiments/arm_trajectory.h) against the minimum-jerk closed
// form: the path passes through every waypoint, is at rest there, peaks at 1.875 L / T in
// speed and 5.774 L / T^2 in acceleration, and turns on the great arc.

#include "experiments/arm_trajectory.h"
#include "experiments/trial_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace griplab::experiments {
namespace {

Eigen::Isometry3d lifted_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  return T;
}

TEST(ArmTrajectory, PassesThroughEveryWaypointAtRest) {
  const ArmTrajectory arm({0.5, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0,  //
                           1.5, 0.1, 0.2, -0.05, 0.0, 0.0, 0.3});
  const Eigen::Isometry3d T0 = lifted_pose();
  EXPECT_DOUBLE_EQ(arm.duration_s(), 1.5);
  EXPECT_TRUE(arm.pose_W(0.0, T0).isApprox(T0, 1e-14));
  EXPECT_LT((arm.pose_W(0.5, T0).translation() - (T0.translation() + Eigen::Vector3d(0.1, 0, 0))).norm(), 1e-14);
  const Eigen::Isometry3d end = arm.pose_W(1.5, T0);
  EXPECT_LT((end.translation() - (T0.translation() + Eigen::Vector3d(0.1, 0.2, -0.05))).norm(), 1e-14);
  const Eigen::Matrix3d R_expected = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T0.linear();
  EXPECT_LT((end.linear() - R_expected).norm(), 1e-14);
  EXPECT_TRUE(arm.pose_W(7.0, T0).isApprox(end, 1e-15)) << "stays at the last waypoint";
  // At rest at each waypoint: a central difference of the position is zero to O(h^2).
  const double h = 1e-5;
  for (double t : {0.5, 1.5}) {
    const Eigen::Vector3d v = (arm.pose_W(t + h, T0).translation() - arm.pose_W(t - h, T0).translation()) / (2 * h);
    EXPECT_LT(v.norm(), 1e-8) << t;
  }
}

TEST(ArmTrajectory, PeakSpeedAndAccelerationAreTheMinimumJerkClosedForm) {
  const double L = 0.2;
  const double T = 0.8;
  const ArmTrajectory arm({T, 0.0, L, 0.0, 0.0, 0.0, 0.0});
  const Eigen::Isometry3d T0 = Eigen::Isometry3d::Identity();
  const auto y = [&](double t) { return arm.pose_W(t, T0).translation().y(); };
  const double h = 1e-4;
  double v_peak = 0.0;
  double a_peak = 0.0;
  for (int i = 1; i < 8000; ++i) {
    const double t = T * i / 8000.0;
    v_peak = std::max(v_peak, (y(t + h) - y(t - h)) / (2 * h));
    a_peak = std::max(a_peak, (y(t + h) - 2 * y(t) + y(t - h)) / (h * h));
  }
  EXPECT_NEAR(v_peak, 1.875 * L / T, 1e-6);
  EXPECT_NEAR(a_peak, 10.0 / std::sqrt(3.0) * L / (T * T), 1e-4);
  EXPECT_DOUBLE_EQ(y(T / 2), L / 2);
}

TEST(ArmTrajectory, TurnsOnTheGreatArc) {
  const ArmTrajectory arm({1.0, 0.0, 0.0, 0.0, 0.8, 0.0, 0.0});
  const Eigen::Isometry3d T0 = Eigen::Isometry3d::Identity();
  for (double t : {0.25, 0.5, 0.75}) {
    const Eigen::AngleAxisd turn(arm.pose_W(t, T0).linear());
    EXPECT_NEAR(turn.angle(), 0.8 * minimum_jerk(t), 1e-12) << t;
    EXPECT_NEAR(std::abs(turn.axis().x()), 1.0, 1e-12) << t;
    EXPECT_LT(arm.pose_W(t, T0).translation().norm(), 1e-15) << "rotates about the hand origin";
  }
}

TEST(ArmTrajectory, NoWaypointsLeavesTheLiftedPoseBitForBit) {
  const ArmTrajectory arm;
  const Eigen::Isometry3d T0 = lifted_pose();
  EXPECT_EQ(arm.pose_W(0.3, T0).matrix(), T0.matrix());
  EXPECT_EQ(arm.duration_s(), 0.0);
}

TEST(ArmTrajectory, BadListsAreRefusedWithTheirReason) {
  EXPECT_TRUE(validate_arm_waypoints({}).empty());
  EXPECT_TRUE(validate_arm_waypoints({1, 0, 0, 0, 0, 0, 0}).empty());
  const auto first = [](const std::vector<double>& flat) {
    const std::vector<std::string> p = validate_arm_waypoints(flat);
    return p.empty() ? std::string() : p.front();
  };
  EXPECT_NE(first({1, 0, 0}).find("7 per waypoint"), std::string::npos);
  EXPECT_NE(first({0, 0, 0, 0, 0, 0, 0}).find("t_s = 0"), std::string::npos);
  EXPECT_NE(first({1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}).find("waypoint 2: t_s = 1"), std::string::npos);
  EXPECT_NE(first({NAN, 0, 0, 0, 0, 0, 0}).find("t_s = nan"), std::string::npos);
  EXPECT_NE(first({1, 6, 0, 0, 0, 0, 0}).find("offset 6 m"), std::string::npos);
  EXPECT_NE(first({1, 0, 0, NAN, 0, 0, 0}).find("offset nan"), std::string::npos);
  EXPECT_NE(first({1, 0, 0, 0, 0, 20, 0}).find("angle 20 rad"), std::string::npos);
  const std::vector<double> many(7 * (kMaxArmWaypoints + 1), 0.0);
  EXPECT_NE(first(many).find("at most"), std::string::npos);
}

TEST(TrialProtocol, TransportRunsBetweenLiftAndHoldOnlyWithWaypoints) {
  TrialProtocol p;
  EXPECT_EQ(next_timed_phase(LiftPhase::lift, p.lift_s, p), LiftPhase::hold);
  p.arm_waypoints = {0.5, 0, 0.1, 0, 0, 0, 0, 1.25, 0, 0, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(p.transport_s(), 1.25);
  EXPECT_EQ(next_timed_phase(LiftPhase::lift, p.lift_s, p), LiftPhase::transport);
  EXPECT_EQ(next_timed_phase(LiftPhase::transport, 1.2, p), LiftPhase::transport);
  EXPECT_EQ(next_timed_phase(LiftPhase::transport, 1.25, p), LiftPhase::hold);
  EXPECT_DOUBLE_EQ(p.longest_trial_s(), p.settle_s + p.close_timeout_s + p.squeeze_s + p.lift_s + 1.25 + p.hold_s);
  const ArmTrajectory arm(p.arm_waypoints);
  const Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d mid = hand_target_W(LiftPhase::transport, 0.5, p, arm, start);
  EXPECT_NEAR(mid.translation().y(), 0.1, 1e-15);
  EXPECT_NEAR(mid.translation().z(), p.lift_height_m, 1e-15);
  EXPECT_NEAR(hand_target_W(LiftPhase::hold, 0.0, p, arm, start).translation().y(), 0.0, 1e-15);
}

}  // namespace
}  // namespace griplab::experiments
