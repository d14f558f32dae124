// The LEAP Hand (assets/hands/leap_hand.toml) grasping and holding a box in a HandScene,
// against closed-form answers, and its card loader against broken cards.
//
//   StaticHoldCarriesTheWeight: a held, lifted object is in static equilibrium, so the
//     contact forces the hand exerts on it sum to m g upward and every one of them lies in
//     its Coulomb cone.
//   ServoTorqueIsJacobianTransposeOfTipForce: the fingers are in static equilibrium too, so
//     each joint's servo torque balances gravity on the links it carries and the contact
//     forces on them: tau_servo = -sum_l J_l(c_l)^T m_l g - sum_c J_c^T f_c.
//   OpenHandKeepsItsPostureInFreeAir: servos holding a constant target in free air do not
//     drift once they have sagged to their static pose.
//   BadHandCards: every broken card throws InputError naming the card file and the key.
//
// The grasp is closed as hand_trial.h's squeeze protocol closes it: each finger's step s
// grows along its own joints' share of the card's delta_q_grasp until its fingertip reads
// contact, then a fixed extra squeeze; then the palm lifts on a cosine profile and holds.

#include "engine/hand_scene.h"
#include "engine/input_error.h"
#include "engine/robot/articulated_hand.h"
#include "engine/robot/multibody_world.h"
#include "experiments/hand_card.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace griplab::engine {
namespace {

namespace fs = std::filesystem;

// Tolerances, fixed before the runs.
constexpr double kForceSumTolerance = 0.02;       // |sum f_on_object + m g| / (m g)
constexpr double kConeSlack = 1e-6;               // relative: |f_t| <= mu N (1 + slack)
constexpr double kTableForceTolerance_N = 1e-9;   // the lifted object does not touch the table
constexpr double kJacobianTolerance = 0.02;       // relative to |J^T f| of each checked joint
constexpr double kJacobianMinTorque_Nm = 0.01;    // joints checked: |J^T f| above this
constexpr double kDriftTolerance_m = 1e-3;        // fingertip drift over 10 s in free air
constexpr double kMaxTestWall_s = 30.0;           // each simulation test's budget
constexpr double kSamePoint_m = 1e-12;            // a point read back through T -> W

// The grasp protocol.
constexpr double kSettle_s = 0.5;           // hand at the pre-grasp, object settles
constexpr double kCloseRate_per_s = 0.5;    // squeeze step rate while closing
constexpr double kContact_N = 0.05;         // a fingertip touches above this normal force
constexpr double kCloseTimeout_s = 3.0;     // fingers not touching by then stay where they are
constexpr double kSqueezeExtra = 0.1;       // extra step once touching
constexpr double kSqueeze_s = 0.5;          // over this time, cosine profile
constexpr double kLift_m = 0.05;
constexpr double kLift_s = 1.0;
constexpr double kHold_s = 1.0;
constexpr double kChecked_s = 0.5;          // the checks use the last 0.5 s of the hold

fs::path leap_card() { return fs::path(GRIPLAB_SOURCE_DIR) / "assets/hands/leap_hand.toml"; }
fs::path leap_urdf() {
  return fs::path(GRIPLAB_SOURCE_DIR) / "assets/hands/leap_hand/leap_hand.urdf";
}

std::shared_ptr<HandModel> leap_model() {
  auto loaded = experiments::load_hand_card(leap_card());
  auto model = std::make_shared<HandModel>();
  model->card = loaded.card;
  model->robot = loaded.robot;
  return model;
}

double cosine_blend(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return 0.5 * (1.0 - std::cos(std::numbers::pi * s));
}

double wall_s(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// A 50 mm cube: the thumb, index and middle reach it; the ring finger passes beside it and
/// closes until the timeout.
ObjectSpec held_box() {
  ObjectSpec o;
  o.name = "box";
  o.shape = ShapeKind::box;
  o.size_m = Eigen::Vector3d(0.05, 0.05, 0.05);
  o.mass_kg = 0.05;
  o.mu = 0.8;
  o.mu_table = 0.5;
  return o;
}

/// Sum of the ideal normal forces of fingertip `finger` on the object [N].
double tip_normal_N(const HandScene& scene, int finger, std::vector<TactileContact>& scratch) {
  scene.tactile_contacts(finger, scratch);
  double n = 0.0;
  for (const TactileContact& c : scratch) n += c.normal_N();
  return n;
}

/// The object's BodyId, found as the body behind one of the tactile contacts (the scene does
/// not expose it): the link contact of the same tip at the same point. Invalid if no tip
/// touches the object.
BodyId object_id(const HandScene& scene) {
  std::vector<TactileContact> tactile;
  std::vector<BodyContact> link;
  for (int f = 0; f < scene.tactile_sensor_count(); ++f) {
    scene.tactile_contacts(f, tactile);
    if (tactile.empty()) continue;
    const Eigen::Vector3d p_W = scene.tactile_pose_W(f) * tactile.front().p_P;
    scene.hand().link_contacts(scene.tip_link(f), link);
    for (const BodyContact& c : link) {
      if ((c.p_W - p_W).norm() < kSamePoint_m && c.normal_N > 0.0) return c.other;
    }
  }
  return {};
}

/// A grasp of held_box() run to the end of the hold, the scene left in its last state.
struct GraspRun {
  std::unique_ptr<HandScene> scene;
  std::vector<double> s_touch;  ///< squeeze step at first contact, per finger; < 0 never
  std::vector<bool> touching;
};

/// Settle, close, squeeze, lift, hold (file comment); `each_checked_step` is called after
/// every step of the last kChecked_s of the hold.
GraspRun run_grasp(std::shared_ptr<const HandModel> model,
                   const std::function<void(const HandScene&)>& each_checked_step) {
  HandSceneSpec spec;
  spec.object = held_box();
  spec.hand = std::move(model);
  GraspRun run;
  run.scene = std::make_unique<HandScene>(spec);
  HandScene& scene = *run.scene;
  const double dt = scene.time_step_s();
  const int fingers = scene.tactile_sensor_count();
  const HandCardSpec& card = scene.card();

  const Eigen::VectorXd q_pre = scene.to_hand_order(card.pre_grasp_posture_rad);
  const Eigen::VectorXd delta = scene.to_hand_order(card.delta_q_grasp_rad);
  std::vector<Eigen::VectorXd> delta_f;  // each finger's share of delta_q_grasp
  for (const FingerSpec& f : card.fingers) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(delta.size());
    for (const std::string& j : f.joints) {
      const int i = scene.hand().joint_index(j);
      d[i] = delta[i];
    }
    delta_f.push_back(d);
  }
  std::vector<double> s(static_cast<std::size_t>(fingers), 0.0);
  run.s_touch.assign(s.size(), -1.0);
  run.touching.assign(s.size(), false);
  std::vector<TactileContact> scratch;
  const Eigen::Isometry3d T_W_B0 = scene.initial_hand_pose_W();

  auto command = [&](double lift_m) {
    Eigen::VectorXd q = q_pre;
    for (std::size_t f = 0; f < s.size(); ++f) q += s[f] * delta_f[f];
    scene.hand().set_joint_targets(q);
    Eigen::Isometry3d T = T_W_B0;
    T.translation().z() += lift_m;
    scene.set_hand_target(T);
  };
  const auto steps = [dt](double t_s) { return std::lround(t_s / dt); };

  for (long k = 0; k < steps(kSettle_s); ++k) {
    command(0.0);
    scene.step();
  }
  for (long k = 0; k < steps(kCloseTimeout_s); ++k) {
    bool all = true;
    for (std::size_t f = 0; f < s.size(); ++f) {
      if (!run.touching[f] && tip_normal_N(scene, static_cast<int>(f), scratch) > kContact_N) {
        run.touching[f] = true;
        run.s_touch[f] = s[f];
      }
      if (!run.touching[f]) s[f] += kCloseRate_per_s * dt;
      all = all && run.touching[f];
    }
    if (all) break;
    command(0.0);
    scene.step();
  }
  for (long k = 0; k < steps(kSqueeze_s); ++k) {
    const double ramp = cosine_blend(static_cast<double>(k + 1) / static_cast<double>(steps(kSqueeze_s)));
    for (std::size_t f = 0; f < s.size(); ++f) {
      if (run.touching[f]) s[f] = run.s_touch[f] + kSqueezeExtra * ramp;
    }
    command(0.0);
    scene.step();
  }
  for (long k = 0; k < steps(kLift_s); ++k) {
    command(kLift_m * cosine_blend(static_cast<double>(k + 1) / static_cast<double>(steps(kLift_s))));
    scene.step();
  }
  const long hold = steps(kHold_s);
  for (long k = 0; k < hold; ++k) {
    command(kLift_m);
    scene.step();
    if (k >= hold - steps(kChecked_s)) each_checked_step(scene);
  }
  return run;
}

std::string describe_touch(const GraspRun& run, const HandCardSpec& card) {
  std::ostringstream os;
  for (std::size_t f = 0; f < run.touching.size(); ++f) {
    os << (f ? ", " : "") << card.fingers[f].name << " "
       << (run.touching[f] ? "touched at s = " + std::to_string(run.s_touch[f]) : "never touched");
  }
  return os.str();
}

// Object held 50 mm above the table, after the lift, for the last 0.5 s of a 1 s hold: the
// hand's contact forces on it (fingertips from the tactile contacts, T -> W, negated since
// f_P is the force ON the sensor; every other link from link_contacts, negated since f_W is
// the force ON the link) sum to -m g_W, every contact is inside its cone |f_t| <= mu N, and
// the table carries nothing.
TEST(LeapHandGraspTest, StaticHoldCarriesTheWeight) {
  const auto start = std::chrono::steady_clock::now();
  const ObjectSpec box = held_box();
  const Eigen::Vector3d weight_W(0, 0, box.mass_kg * WorldSettings{}.gravity_z_m_s2);
  const double mg = weight_W.norm();

  double worst_sum_error = 0.0;     // |F + m g| / m g
  double worst_cone_ratio = 0.0;    // |f_t| / (mu N)
  double worst_table_N = 0.0;
  double worst_other_link_N = 0.0;  // largest contact force of a non-tip link on the object
  int contacts_checked = 0;
  int steps_without_object = 0;
  Eigen::Vector3d last_sum_W = Eigen::Vector3d::Zero();
  std::vector<TactileContact> tactile;
  std::vector<BodyContact> link;
  const auto check = [&](const HandScene& scene) {
    const BodyId object = object_id(scene);
    if (!object.valid()) {
      ++steps_without_object;
      return;
    }
    Eigen::Vector3d F_W = Eigen::Vector3d::Zero();
    std::vector<bool> is_tip(static_cast<std::size_t>(scene.hand().num_links()), false);
    for (int f = 0; f < scene.tactile_sensor_count(); ++f) {
      is_tip[static_cast<std::size_t>(scene.tip_link(f))] = true;
      scene.tactile_contacts(f, tactile);
      const Eigen::Matrix3d R_W_T = scene.tactile_pose_W(f).linear();
      for (const TactileContact& c : tactile) F_W -= R_W_T * c.f_P;
    }
    for (int l = 0; l < scene.hand().num_links(); ++l) {
      scene.hand().link_contacts(l, link);
      for (const BodyContact& c : link) {
        if (!(c.other == object)) continue;
        if (!is_tip[static_cast<std::size_t>(l)]) {
          F_W -= c.f_W();
          worst_other_link_N = std::max(worst_other_link_N, c.f_W().norm());
        }
        ++contacts_checked;
        if (c.normal_N > 0.0) {
          worst_cone_ratio = std::max(worst_cone_ratio, c.friction_W.norm() / (box.mu * c.normal_N));
        } else {
          worst_cone_ratio = std::max(worst_cone_ratio, c.friction_W.norm() > 0.0 ? HUGE_VAL : 0.0);
        }
      }
    }
    last_sum_W = F_W;
    worst_sum_error = std::max(worst_sum_error, (F_W + weight_W).norm() / mg);
    worst_table_N = std::max(worst_table_N, scene.table_normal_force_N());
  };
  const auto model = leap_model();
  const GraspRun run = run_grasp(model, check);
  const std::string touch = describe_touch(run, model->card);
  std::cout << "fingers: " << touch << "\nlast sum of contact forces on the object: "
            << last_sum_W.transpose() << " N (m g = " << mg << " N)\nworst |F + m g| / m g = "
            << worst_sum_error << ", worst |f_t| / (mu N) = " << worst_cone_ratio
            << ", worst table normal = " << worst_table_N
            << " N, largest non-tip link force = " << worst_other_link_N
            << " N, object z = " << run.scene->object_state().T_W_B.translation().z() << " m\n";

  EXPECT_TRUE(run.scene->failure().empty()) << run.scene->failure();
  EXPECT_EQ(steps_without_object, 0) << "steps of the checked window with no fingertip contact";
  EXPECT_GT(contacts_checked, 0);
  EXPECT_LT(worst_sum_error, kForceSumTolerance) << touch;
  EXPECT_LE(worst_cone_ratio, 1.0 + kConeSlack);
  EXPECT_LT(worst_table_N, kTableForceTolerance_N);
  // Lifted with the palm: it rested at half its height and rose kLift_m, give or take its
  // slip tolerance.
  EXPECT_NEAR(run.scene->object_state().T_W_B.translation().z(), 0.5 * box.size_m.z() + kLift_m,
              box.slip_tolerance_m);
  EXPECT_LT(wall_s(start), kMaxTestWall_s);
  RecordProperty("worst_force_sum_error", std::to_string(worst_sum_error));
  RecordProperty("worst_cone_ratio", std::to_string(worst_cone_ratio));
}


/// Joint-space balance of the hand after the last step, per joint [N m]:
///   tau_g = sum over links l of J_l(c_l)^T m_l g_W        (gravity on the links)
///   tau_c = sum over contacts c of every link of J_l(p_c)^T f_c, f_c the force ON the link
/// At rest tau_servo + tau_g + tau_c = 0 (M qdd = 0, no joint friction or limit acting):
/// the servo holds -tau_g for gravity and J^T f_tip = -tau_c for the forces the links exert
/// on what they touch.
struct JointBalance {
  Eigen::VectorXd tau_servo, tau_g, tau_c;
  int contacts = 0;
  int non_object_contacts = 0;  ///< link-link or link-table contacts with force
};

JointBalance joint_balance(const ArticulatedHand& hand, const RobotDescription& robot,
                           BodyId object, double gravity_z_m_s2) {
  JointBalance b;
  const int n = hand.num_joints();
  b.tau_servo = hand.joints().servo_effort;
  b.tau_g = Eigen::VectorXd::Zero(n);
  b.tau_c = Eigen::VectorXd::Zero(n);
  const Eigen::Vector3d g_W(0, 0, gravity_z_m_s2);
  std::vector<BodyContact> contacts;
  for (int l = 0; l < hand.num_links(); ++l) {
    const LinkDescription& link = robot.links[static_cast<std::size_t>(l)];
    b.tau_g += hand.jacobian_W(l, link.T_L_I.translation()).topRows<3>().transpose() *
               (link.mass_kg * g_W);
    hand.link_contacts(l, contacts);
    const Eigen::Isometry3d T_L_W = hand.link_pose_W(l).inverse();
    for (const BodyContact& c : contacts) {
      if (c.f_W().isZero()) continue;
      ++b.contacts;
      if (!(c.other == object)) ++b.non_object_contacts;
      b.tau_c += hand.jacobian_W(l, T_L_W * c.p_W).topRows<3>().transpose() * c.f_W();
    }
  }
  return b;
}

// At the static hold of StaticHoldCarriesTheWeight, every joint of every finger: the servo
// torque minus the torque it spends on gravity equals J^T f_tip, within 2 % of |J^T f_tip|
// wherever that exceeds 0.01 N m, at every step of the last 0.5 s. The URDF's Coulomb joint
// friction (0.001 N m, whose static value is anywhere in +-0.001 N m, 10 % of the smallest
// checked torque) is not in the closed form, so this run's model has it set to zero; its
// viscous damping stays (it acts on qdot, ~0 at rest).
TEST(LeapHandGraspTest, ServoTorqueIsJacobianTransposeOfTipForce) {
  const auto start = std::chrono::steady_clock::now();
  auto model = leap_model();
  for (JointDescription& j : model->robot.joints) j.friction = 0.0;
  const double gz = WorldSettings{}.gravity_z_m_s2;

  double worst_rel = 0.0;
  std::string worst_where;
  double largest_JtF_Nm = 0.0;
  int checked = 0;
  int non_object_contacts = 0;
  double closest_to_limit_rad = HUGE_VAL;
  const auto check = [&](const HandScene& scene) {
    const ArticulatedHand& hand = scene.hand();
    const JointBalance b = joint_balance(hand, model->robot, object_id(scene), gz);
    non_object_contacts = std::max(non_object_contacts, b.non_object_contacts);
    const Eigen::VectorXd q = hand.joints().q;
    for (const FingerSpec& finger : scene.card().fingers) {
      for (const std::string& name : finger.joints) {
        const int j = hand.joint_index(name);
        const JointDescription& jd =
            model->robot.joints[static_cast<std::size_t>(model->robot.joint_index(name))];
        closest_to_limit_rad =
            std::min({closest_to_limit_rad, q[j] - jd.lower, jd.upper - q[j]});
        const double JtF = -b.tau_c[j];  // J^T of the forces the links exert
        largest_JtF_Nm = std::max(largest_JtF_Nm, std::abs(JtF));
        if (std::abs(JtF) <= kJacobianMinTorque_Nm) continue;
        ++checked;
        const double rel = std::abs(b.tau_servo[j] - (-b.tau_g[j]) - JtF) / std::abs(JtF);
        if (rel > worst_rel) {
          worst_rel = rel;
          std::ostringstream os;
          os << finger.name << " joint \"" << name << "\" at t = " << scene.time_s()
             << " s: tau_servo " << b.tau_servo[j] << ", -tau_g " << -b.tau_g[j] << ", J^T f "
             << JtF << " N m";
          worst_where = os.str();
        }
      }
    }
  };
  const GraspRun run = run_grasp(model, check);
  std::cout << "fingers: " << describe_touch(run, model->card) << "\nchecked " << checked
            << " joint-steps; worst relative error " << worst_rel << " (" << worst_where
            << "); largest |J^T f| " << largest_JtF_Nm << " N m; link-link/table contacts "
            << non_object_contacts << "; closest joint to a limit " << closest_to_limit_rad
            << " rad\n";
  EXPECT_TRUE(run.scene->failure().empty()) << run.scene->failure();
  EXPECT_GT(checked, 0);
  EXPECT_LT(worst_rel, kJacobianTolerance) << worst_where;
  EXPECT_LT(wall_s(start), kMaxTestWall_s);
  RecordProperty("worst_jacobian_relative_error", std::to_string(worst_rel));
}


// The hand alone in free air, palm down (fingers horizontal: the largest gravity torques), built
// with the card's settings and its servos holding the card's open posture for 10.5 s at
// 1 kHz: after a 0.5 s settle (the servo springs sag to kp (q* - q) = -tau_g), every
// fingertip pad centre stays within 1 mm of where it settled.
TEST(LeapHandGraspTest, OpenHandKeepsItsPostureInFreeAir) {
  const auto start = std::chrono::steady_clock::now();
  const auto model = leap_model();
  const HandCardSpec& card = model->card;
  MultibodyWorld world{WorldSettings{}};
  HandSettings settings;
  settings.T_W_B.translation() = Eigen::Vector3d(0, 0, 0.4);  // z_B up: palm faces the table
  settings.T_B_S = card.T_B_S;
  settings.gains = {card.servo_kp_Nm_per_rad, card.servo_kd_Nm_s_per_rad};
  settings.no_collision_pairs = card.self_collision_exclude;
  ArticulatedHand hand(world, model->robot, settings);
  Eigen::VectorXd q_open = Eigen::VectorXd::Zero(hand.num_joints());
  for (std::size_t i = 0; i < card.posture_joints.size(); ++i) {
    q_open[hand.joint_index(card.posture_joints[i])] = card.open_posture_rad[static_cast<Eigen::Index>(i)];
  }
  hand.reset_joint_positions(q_open);
  hand.set_joint_targets(q_open);
  hand.set_flange_target(hand.wrist_pose_W());

  const auto pads_W = [&] {
    std::vector<Eigen::Vector3d> p;
    for (const FingerSpec& f : card.fingers) {
      p.push_back((hand.link_pose_W(hand.link_index(f.tip_link)) * f.T_L_T).translation());
    }
    return p;
  };
  const std::vector<Eigen::Vector3d> open_W = pads_W();
  const double dt = world.settings().time_step_s;
  for (long k = 0; k < std::lround(0.5 / dt); ++k) world.step();
  const std::vector<Eigen::Vector3d> settled_W = pads_W();
  double sag_m = 0.0;
  for (std::size_t i = 0; i < open_W.size(); ++i) sag_m = std::max(sag_m, (settled_W[i] - open_W[i]).norm());

  double worst_m = 0.0;
  for (long k = 0; k < std::lround(10.0 / dt); ++k) {
    world.step();
    const std::vector<Eigen::Vector3d> now_W = pads_W();
    for (std::size_t i = 0; i < now_W.size(); ++i) {
      worst_m = std::max(worst_m, (now_W[i] - settled_W[i]).norm());
    }
  }
  std::cout << "sag in the 0.5 s settle " << 1e3 * sag_m << " mm; worst drift over 10 s "
            << 1e3 * worst_m << " mm\n";
  EXPECT_LT(worst_m, kDriftTolerance_m);
  EXPECT_LT(wall_s(start), kMaxTestWall_s);
  RecordProperty("worst_fingertip_drift_mm", std::to_string(1e3 * worst_m));
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `text` with every `from` replaced by `to`; `count` says how many there were.
std::string replace_all(std::string text, const std::string& from, const std::string& to,
                        int& count) {
  count = 0;
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
    ++count;
  }
  return text;
}

struct CardBreak {
  const char* name;  ///< also the card's file name
  std::vector<std::pair<std::string, std::string>> edits;  ///< (from, to), each must match
  const char* key;   ///< what the message must name
};

// Copies of the LEAP card, each broken in one place (its urdf made absolute so the copies
// load from a temporary folder): each throws InputError naming the card file and the key.
TEST(LeapHandGraspTest, BadHandCards) {
  const fs::path dir = fs::path(GRIPLAB_BINARY_DIR) / "test_tmp" / "LeapHandGraspTest_BadHandCards";
  fs::remove_all(dir);
  fs::create_directories(dir);
  int n = 0;
  const std::string card = replace_all(read_text(leap_card()), "urdf = \"leap_hand/leap_hand.urdf\"",
                                       "urdf = \"" + leap_urdf().string() + "\"", n);
  ASSERT_EQ(n, 1) << "the card's urdf line changed";

  const std::vector<CardBreak> breaks = {
      {"unknown_tip_link", {{"tip_link = \"fingertip\"", "tip_link = \"fingertip_9\""}},
       "hand.fingers \"index\".tip_link"},
      {"unknown_finger_joint", {{"joints = [\"1\", \"0\", \"2\", \"3\"]", "joints = [\"1\", \"0\", \"2\", \"31\"]"}},
       "hand.fingers \"index\".joints"},
      {"posture_wrong_length", {{"0.38, -0.32]", "0.38]"}}, "hand.pre_grasp_posture_rad"},
      {"posture_outside_limit", {{"open_posture_rad = [0.0,", "open_posture_rad = [9.0,"}},
       "hand.open_posture_rad"},
      {"missing_hand_table",
       {{"[hand]\n", "[gripper]\n"}, {"[[hand.fingers]]", "[[gripper.fingers]]"},
        {"[[hand.synergies]]", "[[gripper.synergies]]"}},
       "[hand]"},
      {"synergy_unknown_follower", {{"follow_index = [\"middle\"]", "follow_index = [\"pinky\"]"}},
       "hand.synergies \"tripod\".follow_index"},
      {"synergy_named_twice", {{"name = \"power\"", "name = \"tripod\""}}, "hand.synergies \"tripod\""},
      {"unknown_kind", {{"kind = \"urdf\"", "kind = \"something\""}}, "hand.kind"},
      {"missing_urdf_file", {{leap_urdf().string(), (dir / "absent_robot.urdf").string()}}, "hand.urdf"},
      {"base_link_not_root", {{"base_link = \"palm_lower\"", "base_link = \"pip\""}}, "hand.base_link"},
      {"exclude_names_missing_link",
       {{"[\"palm_lower\", \"mcp_joint\"],", "[\"palm_lower\", \"no_such_link\"],"}},
       "hand.self_collision_exclude"},
  };

  {  // the unbroken copy loads
    const fs::path file = dir / "unbroken.toml";
    std::ofstream(file) << card;
    EXPECT_NO_THROW((void)experiments::load_hand_card(file));
  }
  for (const CardBreak& b : breaks) {
    SCOPED_TRACE(b.name);
    std::string text = card;
    for (const auto& [from, to] : b.edits) {
      text = replace_all(text, from, to, n);
      ASSERT_GE(n, 1) << "\"" << from << "\" is not in the card";
    }
    const fs::path file = dir / (std::string(b.name) + ".toml");
    std::ofstream(file) << text;
    try {
      (void)experiments::load_hand_card(file);
      ADD_FAILURE() << "loaded without an error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      std::cout << b.name << ": " << what << "\n";
      EXPECT_NE(what.find(file.string()), std::string::npos) << "does not name the card: " << what;
      EXPECT_NE(what.find(b.key), std::string::npos) << "does not name " << b.key << ": " << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw something else than InputError: " << e.what();
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace griplab::engine
