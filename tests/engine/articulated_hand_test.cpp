#include "engine/robot/articulated_hand.h"

#include "engine/input_error.h"
#include "engine/robot/multibody_world.h"
#include "tests/engine/robot_test_urdf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace griplab::engine {
namespace {

using test::box_inertia;
using test::joint_xml;
using test::link_xml;
using test::robot_xml;

constexpr double kG = 9.81;
constexpr double kDt = 1e-3;
// Named tolerances of the brief.
constexpr double kPeriodTolerance = 0.01;       // pendulum period, relative
constexpr double kJacobianTolerance = 1e-9;     // against the analytic Jacobian
constexpr double kServoTorqueTolerance = 0.02;  // servo torque vs gravity torque, relative
constexpr double kWristTolerance = 0.005;       // wrist wrench vs weight, relative
constexpr double kTrackingTolerance_m = 1e-4;   // base pose vs commanded pose
constexpr double kContactTolerance = 0.01;      // contact normal force vs weight, relative
constexpr double kServoLawTolerance = 1e-4;     // servo torque vs kp (q* - q) at rest, relative

const Eigen::Vector3d kPalmSize_m(0.1, 0.08, 0.02);
constexpr double kPalmMass_kg = 0.5;

std::string palm_xml() {
  return link_xml("palm", kPalmMass_kg, Eigen::Vector3d::Zero(),
                  box_inertia(kPalmMass_kg, kPalmSize_m), kPalmSize_m);
}

WorldSettings world_settings() {
  WorldSettings s;
  s.time_step_s = kDt;
  s.gravity_z_m_s2 = -kG;
  s.solver_iterations = 50;
  return s;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& p, const Eigen::AngleAxisd& r) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = r.toRotationMatrix();
  T.translation() = p;
  return T;
}

Eigen::Isometry3d translation(const Eigen::Vector3d& p) {
  return pose(p, Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ()));
}

/// World position of the centre of mass of every link, and the total.
Eigen::Vector3d com_W(const ArticulatedHand& hand, const RobotDescription& robot) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int l = 0; l < hand.num_links(); ++l) {
    const LinkDescription& link = robot.links[static_cast<std::size_t>(l)];
    sum += link.mass_kg * (hand.link_pose_W(l) * link.T_L_I.translation());
  }
  return sum / robot.total_mass_kg();
}

// (a) A pendulum: one link on a continuous joint about y_B, servo off, hanging below the held
// palm. Small oscillations have the period 2 pi sqrt(I_pivot / (m g l)).
TEST(ArticulatedHandTest, PendulumPeriodMatchesSmallOscillationFormula) {
  const double m = 0.1;
  const double l = 0.1;
  const Eigen::Vector3d I_c(1e-4, 1e-4, 2e-5);
  const RobotDescription robot = test::load_urdf_text(
      "pendulum.urdf",
      robot_xml(palm_xml() + link_xml("bob", m, Eigen::Vector3d(0, 0, -l), I_c) +
                joint_xml("swing", "continuous", "palm", "bob", Eigen::Vector3d(0, 0, -0.02),
                          Eigen::Vector3d::UnitY())));
  MultibodyWorld world(world_settings());
  HandSettings settings;
  settings.T_W_B = translation(Eigen::Vector3d(0, 0, 0.5));
  settings.servos_on = false;
  settings.q0 = Eigen::VectorXd::Constant(1, 0.05);
  ArticulatedHand hand(world, robot, settings);
  hand.set_flange_target(settings.T_W_B);

  const double expected_s =
      2.0 * std::numbers::pi * std::sqrt((I_c.y() + m * l * l) / (m * kG * l));
  std::vector<double> upward_crossings_s;
  double q_prev = hand.joints().q[0];
  for (int k = 0; k < 8000; ++k) {
    world.step();
    const double q = hand.joints().q[0];
    if (q_prev < 0.0 && q >= 0.0) {
      upward_crossings_s.push_back(world.time_s() - kDt * q / (q - q_prev));
    }
    q_prev = q;
  }
  ASSERT_GE(upward_crossings_s.size(), 8u);
  const double period_s = (upward_crossings_s.back() - upward_crossings_s.front()) /
                          static_cast<double>(upward_crossings_s.size() - 1);
  EXPECT_NEAR(period_s / expected_s, 1.0, kPeriodTolerance)
      << "period " << period_s << " s, expected " << expected_s << " s";
}

// (b) A planar 3-joint chain (all axes z_B) on a tilted base: the Jacobian of a point on the
// last link is z x (p - p_i) (linear) and z (angular) for each joint i.
TEST(ArticulatedHandTest, JacobianOfPlanarChainIsAnalytic) {
  const double L[3] = {0.05, 0.04, 0.03};
  const Eigen::Vector3d I(1e-5, 1e-5, 1e-5);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const std::string body =
      palm_xml() + link_xml("l1", 0.05, Eigen::Vector3d(L[0] / 2, 0, 0), I) +
      link_xml("l2", 0.04, Eigen::Vector3d(L[1] / 2, 0, 0.001), I) +
      link_xml("l3", 0.03, Eigen::Vector3d(L[2] / 2, 0.002, 0), I) +
      joint_xml("j1", "revolute", "palm", "l1", Eigen::Vector3d(0.05, 0, 0), z) +
      joint_xml("j2", "revolute", "l1", "l2", Eigen::Vector3d(L[0], 0, 0), z) +
      joint_xml("j3", "revolute", "l2", "l3", Eigen::Vector3d(L[1], 0, 0), z);
  const RobotDescription robot = test::load_urdf_text("planar.urdf", robot_xml(body));
  MultibodyWorld world(world_settings());
  HandSettings settings;
  settings.T_W_B = pose(Eigen::Vector3d(0.1, -0.2, 0.4),
                        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  ArticulatedHand hand(world, robot, settings);
  const Eigen::Vector3d q(0.3, -0.5, 0.8);
  hand.reset_joint_positions(q);

  // Analytic forward kinematics: T_W_Li = T_W_B * prod (T(origin_i) Rz(q_i)).
  const Eigen::Vector3d origins[3] = {{0.05, 0, 0}, {L[0], 0, 0}, {L[1], 0, 0}};
  Eigen::Isometry3d T = settings.T_W_B;
  Eigen::Vector3d p_joint_W[3];
  for (int i = 0; i < 3; ++i) {
    T = T * translation(origins[i]) * pose(Eigen::Vector3d::Zero(), Eigen::AngleAxisd(q[i], z));
    p_joint_W[i] = T.translation();
    EXPECT_LT((hand.link_pose_W(i + 1).matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
  const Eigen::Vector3d p_L(0.025, 0.01, 0.002);
  const Eigen::Vector3d p_W = T * p_L;
  const Eigen::Vector3d z_W = settings.T_W_B.linear() * z;
  Eigen::Matrix<double, 6, Eigen::Dynamic> expected(6, 3);
  for (int i = 0; i < 3; ++i) {
    expected.col(i) << z_W.cross(p_W - p_joint_W[i]), z_W;
  }
  const auto J = hand.jacobian_W(3, p_L);
  EXPECT_LT((J - expected).cwiseAbs().maxCoeff(), kJacobianTolerance) << J << "\n\n" << expected;

  // Base columns: a point moves with v_Bc + w x (p - c_B); the link turns with w.
  const auto J_base = hand.base_jacobian_W(3, p_L);
  const Eigen::Vector3d r = p_W - hand.base_pose_W().translation();
  Eigen::Matrix<double, 6, 6> expected_base = Eigen::Matrix<double, 6, 6>::Zero();
  expected_base.topLeftCorner<3, 3>().setIdentity();
  expected_base.bottomRightCorner<3, 3>().setIdentity();
  expected_base.topRightCorner<3, 3>() << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
  EXPECT_LT((J_base - expected_base).cwiseAbs().maxCoeff(), kJacobianTolerance) << J_base;
}

/// A two-link arm along x_B, joints about y_B, held level in the air.
RobotDescription two_link_arm(double m1, double m2, double l1) {
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e(0.06, 0.01, 0.01);
  return test::load_urdf_text(
      "arm.urdf",
      robot_xml(palm_xml() +
                link_xml("upper", m1, Eigen::Vector3d(0.03, 0, 0), box_inertia(m1, e)) +
                link_xml("fore", m2, Eigen::Vector3d(0.04, 0, 0.005), box_inertia(m2, e)) +
                joint_xml("shoulder", "revolute", "palm", "upper", Eigen::Vector3d(0.05, 0, 0), y) +
                joint_xml("elbow", "revolute", "upper", "fore", Eigen::Vector3d(l1, 0, 0), y)));
}

// (c) At rest, each servo's torque balances gravity: tau_i = -sum_k ((c_k - p_i) x m_k g) . a_i
// over the links k it carries, at the pose the arm settled in.
TEST(ArticulatedHandTest, ServoTorqueAtRestBalancesGravity) {
  for (const ServoMethod method :
       {ServoMethod::implicit_constraint, ServoMethod::explicit_torque}) {
    const RobotDescription robot = two_link_arm(0.2, 0.15, 0.06);
    MultibodyWorld world(world_settings());
    HandSettings settings;
    settings.T_W_B = translation(Eigen::Vector3d(0, 0, 0.5));
    settings.q0 = Eigen::Vector2d(0.3, -0.4);
    // kd dt / I ~ 0.2 for these links: inside the explicit method's stability bound too.
    settings.gains = {3.0, 0.02};
    settings.servo_method = method;
    ArticulatedHand hand(world, robot, settings);
    hand.set_flange_target(settings.T_W_B);
    for (int k = 0; k < 3000; ++k) world.step();

    const JointReadings r = hand.joints();
    EXPECT_LT(r.qdot.cwiseAbs().maxCoeff(), 1e-6);
    const Eigen::Vector3d g_W(0, 0, -kG);
    for (int joint = 0; joint < 2; ++joint) {
      const Eigen::Isometry3d T_W_J = hand.link_pose_W(joint + 1);  // child frame = joint frame
      const Eigen::Vector3d a_W = T_W_J.linear() * Eigen::Vector3d::UnitY();
      double gravity_Nm = 0.0;
      for (int link = joint + 1; link <= 2; ++link) {
        const LinkDescription& l = robot.links[static_cast<std::size_t>(link)];
        const Eigen::Vector3d c_W = hand.link_pose_W(link) * l.T_L_I.translation();
        gravity_Nm += (c_W - T_W_J.translation()).cross(l.mass_kg * g_W).dot(a_W);
      }
      EXPECT_NEAR(r.servo_effort[joint] / -gravity_Nm, 1.0, kServoTorqueTolerance)
          << "joint " << joint << " method " << static_cast<int>(method);
      // The servo law itself: tau = kp (q* - q) at rest.
      EXPECT_NEAR(r.servo_effort[joint], 3.0 * (settings.q0[joint] - r.q[joint]),
                  kServoLawTolerance * std::abs(gravity_Nm));
    }
  }
}

/// A palm with a two-link finger: the hand of the wrist and tracking tests.
RobotDescription small_hand() { return two_link_arm(0.05, 0.03, 0.06); }

// (d) Held still, the hand loads the arm with its weight at its centre of mass:
// f_S = R_S_W m g, tau_S = R_S_W ((c - s) x m g).
TEST(ArticulatedHandTest, WristWrenchOfHandHeldStillIsItsWeight) {
  const RobotDescription robot = small_hand();
  MultibodyWorld world(world_settings());
  HandSettings settings;
  settings.T_W_B = pose(Eigen::Vector3d(0, 0, 0.5),
                        Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
  settings.T_B_S =
      pose(Eigen::Vector3d(-0.05, 0.01, 0.01), Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  settings.q0 = Eigen::Vector2d(0.4, 0.5);
  ArticulatedHand hand(world, robot, settings);
  const Eigen::Isometry3d T_W_S = settings.T_W_B * settings.T_B_S;
  hand.set_flange_target(T_W_S);
  for (int k = 0; k < 2000; ++k) world.step();

  const Wrench w = hand.wrist_wrench();
  const Eigen::Vector3d weight_W(0, 0, -robot.total_mass_kg() * kG);
  const Eigen::Matrix3d R_S_W = hand.wrist_pose_W().linear().transpose();
  const Eigen::Vector3d f_expected = R_S_W * weight_W;
  const Eigen::Vector3d lever_W = com_W(hand, robot) - hand.wrist_pose_W().translation();
  const Eigen::Vector3d tau_expected = R_S_W * lever_W.cross(weight_W);
  EXPECT_LT((w.f_S - f_expected).norm(), kWristTolerance * weight_W.norm()) << w.f_S.transpose();
  EXPECT_LT((w.tau_S - tau_expected).norm(), kWristTolerance * tau_expected.norm())
      << w.tau_S.transpose() << " vs " << tau_expected.transpose();
}

// (e) The arm drags the wrist along a translation ramp (and a rotation): the wrist frame is on
// the commanded pose after every step.
TEST(ArticulatedHandTest, WristFollowsCommandedRamp) {
  const RobotDescription robot = small_hand();
  MultibodyWorld world(world_settings());
  HandSettings settings;
  settings.T_W_B = translation(Eigen::Vector3d(0, 0, 0.5));
  settings.q0 = Eigen::Vector2d(0.4, 0.5);
  ArticulatedHand hand(world, robot, settings);
  const Eigen::Vector3d v_m_s(0.1, -0.05, 0.2);
  const Eigen::Vector3d w_rad_s = Eigen::Vector3d(0.2, -0.5, 1.0);
  double worst_m = 0.0;
  double worst_rad = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    const double t = k * kDt;
    const Eigen::Isometry3d target =
        pose(settings.T_W_B.translation() + v_m_s * t,
             Eigen::AngleAxisd(w_rad_s.norm() * t, w_rad_s.normalized()));
    hand.set_flange_target(target);
    world.step();
    const Eigen::Isometry3d actual = hand.wrist_pose_W();
    worst_m = std::max(worst_m, (actual.translation() - target.translation()).norm());
    worst_rad = std::max(worst_rad,
                         Eigen::AngleAxisd(actual.linear() * target.linear().transpose()).angle());
  }
  EXPECT_LT(worst_m, kTrackingTolerance_m);
  EXPECT_LT(worst_rad, 1e-6);
}

// (f) A box resting on the level palm: the palm's contacts with it carry its weight, and the
// wrist then reads hand and box.
TEST(ArticulatedHandTest, BoxRestingOnPalmGivesItsWeightAsNormalForce) {
  const RobotDescription robot = small_hand();
  MultibodyWorld world(world_settings());
  HandSettings settings;
  settings.T_W_B = translation(Eigen::Vector3d(0, 0, 0.5));
  settings.q0 = Eigen::Vector2d(0.0, 0.0);
  ArticulatedHand hand(world, robot, settings);
  hand.set_flange_target(settings.T_W_B);
  RigidBoxSpec box;
  box.size_m = Eigen::Vector3d(0.03, 0.03, 0.03);
  box.mass_kg = 0.2;
  box.T_W_B = translation(Eigen::Vector3d(-0.02, 0, 0.5 + 0.5 * kPalmSize_m.z() + 0.015));
  const BodyId box_id = world.add_box(box);
  for (int k = 0; k < 1000; ++k) world.step();

  std::vector<BodyContact> contacts;
  hand.link_contacts(0, contacts);
  double normal_N = 0.0;
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
  for (const BodyContact& c : contacts) {
    EXPECT_EQ(c.other, box_id);
    EXPECT_NEAR(c.n_W.z(), -1.0, 1e-9);  // the box pushes the palm down
    normal_N += c.normal_N;
    f_W += c.f_W();
  }
  const double weight_N = box.mass_kg * kG;
  EXPECT_GE(contacts.size(), 3u);
  EXPECT_NEAR(normal_N / weight_N, 1.0, kContactTolerance);
  EXPECT_LT((f_W - Eigen::Vector3d(0, 0, -weight_N)).norm(), kContactTolerance * weight_N);

  // The box's own view: the same forces, reversed.
  world.contacts(box_id, contacts);
  Eigen::Vector3d f_box_W = Eigen::Vector3d::Zero();
  for (const BodyContact& c : contacts) f_box_W += c.f_W();
  EXPECT_LT((f_box_W + f_W).norm(), 1e-9 * weight_N);

  const double total_N = (robot.total_mass_kg() + box.mass_kg) * kG;
  EXPECT_NEAR(-hand.wrist_wrench().f_S.z() / total_N, 1.0, kContactTolerance);
}

// A box at rest on the palm tilted by theta about x: friction holds it, so the palm's contacts
// carry m g cos(theta) along the normal and m g sin(theta) along the slope (the lateral
// impulses btMultiBodyConstraintSolver writes back for multibody contacts).
TEST(ArticulatedHandTest, FrictionOnTiltedPalmCarriesTheSlopeComponent) {
  const RobotDescription robot = small_hand();
  MultibodyWorld world(world_settings());
  const double theta = 0.3;
  HandSettings settings;
  settings.T_W_B =
      pose(Eigen::Vector3d(0, 0, 0.5), Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()));
  settings.q0 = Eigen::Vector2d(0.0, 0.0);
  ArticulatedHand hand(world, robot, settings);
  hand.set_flange_target(settings.T_W_B * settings.T_B_S);
  RigidBoxSpec box;
  box.size_m = Eigen::Vector3d(0.03, 0.03, 0.03);
  box.mass_kg = 0.2;
  box.T_W_B =
      settings.T_W_B * translation(Eigen::Vector3d(-0.02, 0, 0.5 * kPalmSize_m.z() + 0.015));
  const BodyId box_id = world.add_box(box);
  world.set_pair_friction(hand.link_body(0), box_id, 1.0);  // tan(0.3) = 0.31: it sticks
  for (int k = 0; k < 1000; ++k) world.step();

  std::vector<BodyContact> contacts;
  hand.link_contacts(0, contacts);
  double normal_N = 0.0;
  Eigen::Vector3d friction_W = Eigen::Vector3d::Zero();
  for (const BodyContact& c : contacts) {
    normal_N += c.normal_N;
    friction_W += c.friction_W;
  }
  const double weight_N = box.mass_kg * kG;
  const Eigen::Vector3d down_slope_W = settings.T_W_B.linear() * -Eigen::Vector3d::UnitY();
  EXPECT_LT((world.rigid_velocity_W(box_id)).norm(), 1e-6);
  EXPECT_NEAR(normal_N / (weight_N * std::cos(theta)), 1.0, kContactTolerance);
  // The box drags the palm down the slope.
  EXPECT_LT((friction_W - weight_N * std::sin(theta) * down_slope_W).norm(),
            kContactTolerance * weight_N * std::sin(theta))
      << friction_W.transpose();
}

/// Displacement of a box resting on `support` (the level palm, or the table when `palm` is
/// false) after 0.2 s of a horizontal pull of `factor` x mu m g along the diagonal of the
/// contact's friction directions (world x and y: btPlaneSpace1 of a vertical normal).
double diagonal_pull_slide_m(bool palm, double factor) {
  const RobotDescription robot = small_hand();
  MultibodyWorld world(world_settings());
  HandSettings settings;
  settings.T_W_B = translation(Eigen::Vector3d(0, 0, 0.5));
  settings.q0 = Eigen::Vector2d(0.0, 0.0);
  ArticulatedHand hand(world, robot, settings);
  RigidBoxSpec box;
  box.size_m = Eigen::Vector3d(0.03, 0.03, 0.03);
  box.mass_kg = 0.2;
  const double support_z = palm ? 0.5 + 0.5 * kPalmSize_m.z() : 0.0;
  box.T_W_B = translation(Eigen::Vector3d(-0.02, 0, support_z + 0.015));
  const BodyId box_id = world.add_box(box);
  const double mu = 0.5;
  world.set_pair_friction(palm ? hand.link_body(0) : world.table(), box_id, mu);
  for (int k = 0; k < 300; ++k) world.step();
  const Eigen::Vector3d start = world.rigid_pose_W(box_id).translation();
  const Eigen::Vector3d pull_W =
      factor * mu * box.mass_kg * kG * Eigen::Vector3d(1, 1, 0).normalized();
  for (int k = 0; k < 200; ++k) {
    world.apply_rigid_force(box_id, pull_W);
    world.step();
  }
  return (world.rigid_pose_W(box_id).translation() - start).norm();
}

// Multibody contacts use Bullet's friction cone: a diagonal pull slips above mu N as along an
// axis, and then slides as Coulomb says, (F - mu N) / m = 0.1 mu g for 0.2 s. Rigid-rigid
// contacts (box on table) use the box: the same pull sticks up to sqrt(2) mu N.
TEST(ArticulatedHandTest, FrictionIsAConeOnLinksAndABoxBetweenRigidBodies) {
  constexpr double kStuck_m = 1e-5;
  constexpr double kSlid_m = 1e-3;
  constexpr double kSlideTolerance = 0.02;  // relative; the slip starts within one step
  EXPECT_LT(diagonal_pull_slide_m(/*palm=*/true, 0.9), kStuck_m);
  const double coulomb_m = 0.5 * (0.1 * 0.5 * kG) * 0.2 * 0.2;
  EXPECT_NEAR(diagonal_pull_slide_m(/*palm=*/true, 1.1) / coulomb_m, 1.0, kSlideTolerance);
  EXPECT_LT(diagonal_pull_slide_m(/*palm=*/false, 1.1), kStuck_m);
  EXPECT_GT(diagonal_pull_slide_m(/*palm=*/false, 1.5), kSlid_m);
}

/// A palm with two overlapping sibling fingers ("left" and "right", each a box) and a finger
/// whose box overlaps the palm's.
RobotDescription overlapping_fingers() {
  const Eigen::Vector3d e(0.02, 0.02, 0.02);
  const Eigen::Vector3d I = box_inertia(0.02, e);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  return test::load_urdf_text(
      "overlap.urdf",
      robot_xml(
          palm_xml() +
          link_xml("left", 0.02, Eigen::Vector3d::Zero(), I, e, Eigen::Vector3d(0, 0.005, 0)) +
          link_xml("right", 0.02, Eigen::Vector3d::Zero(), I, e, Eigen::Vector3d(0, -0.005, 0)) +
          joint_xml("jl", "revolute", "palm", "left", Eigen::Vector3d(0.06, 0.0, 0.02), z) +
          joint_xml("jr", "revolute", "palm", "right", Eigen::Vector3d(0.06, 0.0, 0.02), z)));
}

int count_contacts(const ArticulatedHand& hand, int link, int other_link) {
  std::vector<BodyContact> contacts;
  hand.link_contacts(link, contacts);
  return static_cast<int>(
      std::count_if(contacts.begin(), contacts.end(),
                    [&](const BodyContact& c) { return c.other == hand.link_body(other_link); }));
}

// Parent-child pairs never collide (the fingers' boxes overlap the palm's); sibling links do,
// unless the caller names the pair.
TEST(ArticulatedHandTest, SelfCollisionSkipsParentChildAndNamedPairs) {
  const RobotDescription robot = overlapping_fingers();
  for (const bool exclude : {false, true}) {
    MultibodyWorld world(world_settings());
    HandSettings settings;
    settings.T_W_B = translation(Eigen::Vector3d(0, 0, 0.5));
    if (exclude) settings.no_collision_pairs = {{"left", "right"}};
    ArticulatedHand hand(world, robot, settings);
    hand.set_flange_target(settings.T_W_B);
    world.step();
    EXPECT_EQ(count_contacts(hand, 0, 1) + count_contacts(hand, 0, 2), 0);
    if (exclude) {
      EXPECT_EQ(count_contacts(hand, 1, 2), 0);
    } else {
      EXPECT_GT(count_contacts(hand, 1, 2), 0);
    }
  }
}

// With the servo off, a spinning joint (axis vertical: no gravity torque) loses speed by the
// implicit damping law qd' = qd / (1 + d dt / I), and by Coulomb friction at f dt / I per step
// until it stops.
TEST(ArticulatedHandTest, JointDampingAndFrictionFollowTheirLaws) {
  const double I = 2e-5;
  for (const bool damping : {true, false}) {
    const std::string dynamics =
        damping ? "<dynamics damping=\"0.002\"/>" : "<dynamics friction=\"0.004\"/>";
    const RobotDescription robot = test::load_urdf_text(
        "spin.urdf",
        robot_xml(palm_xml() +
                  link_xml("rotor", 0.02, Eigen::Vector3d::Zero(), Eigen::Vector3d(I, I, I)) +
                  joint_xml("spin", "continuous", "palm", "rotor", Eigen::Vector3d(0, 0, 0.02),
                            Eigen::Vector3d::UnitZ(), 0.5, dynamics)));
    MultibodyWorld world(world_settings());
    HandSettings settings;
    settings.T_W_B = translation(Eigen::Vector3d(0, 0, 0.5));
    ArticulatedHand hand(world, robot, settings);
    hand.set_flange_target(settings.T_W_B);
    hand.set_joint_targets(Eigen::VectorXd::Constant(1, 3.0));  // spin up at the effort limit
    for (int k = 0; k < 8; ++k) world.step();
    hand.set_servos_on(false);
    double qd = hand.joints().qdot[0];
    ASSERT_GT(qd, 100.0);
    for (int k = 0; k < 1000 && qd > 0.0; ++k) {
      world.step();
      const double expected =
          damping ? qd / (1.0 + 0.002 * kDt / I) : std::max(0.0, qd - 0.004 * kDt / I);
      qd = hand.joints().qdot[0];
      ASSERT_NEAR(qd, expected, 1e-9) << (damping ? "damping" : "friction") << ", step " << k;
    }
  }
}

// A massless root frame (a mount) welded to the palm: the floating base carries no mass of its
// own, the palm's fixed link does; the arm still holds the whole weight.
TEST(ArticulatedHandTest, MasslessRootWeldedToPalmIsHeld) {
  const RobotDescription robot = test::load_urdf_text(
      "mount.urdf",
      robot_xml("<link name=\"mount\"/>" + palm_xml() +
                link_xml("finger", 0.05, Eigen::Vector3d(0.02, 0, 0),
                         box_inertia(0.05, Eigen::Vector3d(0.04, 0.01, 0.01))) +
                "<joint name=\"weld\" type=\"fixed\"><parent link=\"mount\"/><child link=\"palm\"/>"
                "<origin xyz=\"0 0 -0.03\"/></joint>\n" +
                joint_xml("knuckle", "revolute", "palm", "finger", Eigen::Vector3d(0.05, 0, 0),
                          Eigen::Vector3d::UnitY())));
  MultibodyWorld world(world_settings());
  HandSettings settings;
  settings.T_W_B = translation(Eigen::Vector3d(0, 0, 0.5));
  ArticulatedHand hand(world, robot, settings);
  hand.set_flange_target(settings.T_W_B);
  for (int k = 0; k < 1000; ++k) world.step();
  const Wrench w = hand.wrist_wrench();
  EXPECT_NEAR(-w.f_S.z() / (robot.total_mass_kg() * kG), 1.0, kWristTolerance);
  EXPECT_LT((hand.base_pose_W().translation() - settings.T_W_B.translation()).norm(),
            kTrackingTolerance_m);
}

TEST(ArticulatedHandTest, BadSettingsAreInputErrors) {
  const RobotDescription robot = small_hand();
  MultibodyWorld world(world_settings());
  HandSettings settings;
  settings.q0 = Eigen::VectorXd::Zero(3);
  settings.no_collision_pairs = {{"palm", "ghost"}};
  try {
    ArticulatedHand hand(world, robot, settings);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("q0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'ghost'"), std::string::npos) << e.what();
  }
}

TEST(ArticulatedHandTest, InitialPostureOutsideTheLimitsIsAnInputError) {
  const RobotDescription robot = small_hand();  // limits [-3, 3]
  MultibodyWorld world(world_settings());
  HandSettings settings;
  settings.q0 = Eigen::Vector2d(3.5, 0.0);
  try {
    ArticulatedHand hand(world, robot, settings);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'shoulder'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace griplab::engine
