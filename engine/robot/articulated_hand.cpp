#include "engine/robot/articulated_hand.h"

#include "engine/field_check.h"
#include "engine/input_error.h"
#include "engine/robot/arm_flange_constraint.h"
#include "engine/robot/bullet_convert.h"
#include "engine/robot/joint_drive_constraint.h"
#include "engine/robot/multibody_builder.h"
#include "engine/robot/multibody_world_internal.h"

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace griplab::engine {
namespace {

bool has_limits(const JointDescription& j) {
  return (j.kind == JointKind::revolute || j.kind == JointKind::prismatic) &&
         std::isfinite(j.lower) && std::isfinite(j.upper);
}

}  // namespace

std::vector<std::string> HandSettings::validate(const RobotDescription& robot) const {
  std::vector<std::string> problems;
  int n = 0;
  for (const JointDescription& j : robot.joints) n += j.moves() ? 1 : 0;
  if (q0.size() != 0 && q0.size() != n) {
    problems.push_back("hand.q0 has " + std::to_string(q0.size()) + " values: expected " +
                       std::to_string(n) + " (one per moving joint of '" + robot.name + "')");
  }
  if (q0.size() == n) {
    int joint = 0;
    for (const JointDescription& j : robot.joints) {
      if (!j.moves()) continue;
      const double q = q0[joint++];
      if (!(q >= j.lower && q <= j.upper)) {
        problems.push_back("hand.q0 = " + std::to_string(q) + " for joint '" + j.name +
                           "': outside its limits [" + std::to_string(j.lower) + ", " +
                           std::to_string(j.upper) + "]");
      }
    }
  }
  if (!(gains.kp >= 0.0) || !(gains.kd >= 0.0)) {
    problems.push_back("hand.gains: kp and kd must be >= 0");
  }
  if (!(link_mu >= 0.0)) problems.push_back("hand.link_mu must be >= 0");
  for (const auto& [a, b] : no_collision_pairs) {
    for (const std::string& name : {a, b}) {
      if (robot.link_index(name) < 0) {
        problems.push_back("hand.no_collision_pairs names link '" + name + "', which '" +
                           robot.name + "' does not have");
      }
    }
  }
  return problems;
}

struct ArticulatedHand::Impl final : StepParticipant {
  MultibodyWorld& owner;
  MultibodyWorld::Impl& world;
  RobotDescription robot;
  HandSettings settings;
  BuiltMultibody mb;
  std::unique_ptr<ArmFlangeConstraint> flange;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> limits;
  std::vector<std::unique_ptr<JointDriveConstraint>> drives;  ///< per joint
  std::vector<int> joint_link;  ///< per joint: its child's description link index
  std::vector<std::string> joint_names;
  std::vector<BodyId> link_bodies;
  std::vector<ServoGains> gains;
  Eigen::VectorXd explicit_effort;  ///< per joint, explicit method only
  double mass_kg = 0.0;
  Eigen::Isometry3d T_B_Kb = Eigen::Isometry3d::Identity();  ///< Bullet base frame in B
  // Scratch of Bullet's Jacobian routine (its API takes non-const arrays).
  mutable btAlignedObjectArray<btScalar> scratch_r;
  mutable btAlignedObjectArray<btVector3> scratch_v;
  mutable btAlignedObjectArray<btMatrix3x3> scratch_m;
  mutable std::vector<btScalar> jac_row;

  Impl(MultibodyWorld& w, const RobotDescription& r, const HandSettings& s)
      : owner(w), world(w.internals()), robot(r), settings(s) {
    if (const auto problems = s.validate(r); !problems.empty()) {
      throw InputError("URDF '" + r.urdf_file.string() + "': " + join_problems(problems));
    }
    mb = build_multibody(robot, s.T_W_B, world.settings.contact_margin_m, s.link_mu);
    T_B_Kb = mb.T_L_K[0];
    mass_kg = robot.total_mass_kg();
    index_joints();
    add_to_world();
    exclude_collisions();
    add_constraints();
    const Eigen::VectorXd q0 =
        s.q0.size() ? s.q0 : Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joint_link.size()));
    reset_joints(q0);
    flange->T_W_Bc_target = bt::to_eigen(mb.body->getBaseWorldTransform());
    world.add_participant(this);
  }

  ~Impl() override {
    world.remove_participant(this);
    btMultiBodyDynamicsWorld& w = *world.world;
    w.removeMultiBodyConstraint(flange.get());
    for (auto& c : limits) w.removeMultiBodyConstraint(c.get());
    for (auto& c : drives) w.removeMultiBodyConstraint(c.get());
    for (auto& c : mb.colliders) w.removeCollisionObject(c.get());
    for (const BodyId id : link_bodies) world.unregister_body(id);
    w.removeMultiBody(mb.body.get());
  }

  int joint_count() const { return static_cast<int>(joint_link.size()); }
  btMultiBody& body() const { return *mb.body; }
  int bullet_of_joint(int joint) const {
    return bullet_link(joint_link[static_cast<std::size_t>(joint)]);
  }

  void index_joints() {
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
      if (!robot.joints[j].moves()) continue;
      joint_link.push_back(static_cast<int>(j) + 1);
      joint_names.push_back(robot.joints[j].name);
    }
    gains.assign(joint_link.size(), settings.gains);
    explicit_effort = Eigen::VectorXd::Zero(joint_count());
  }

  void add_to_world() {
    btMultiBodyDynamicsWorld& w = *world.world;
    w.addMultiBody(mb.body.get());
    for (std::size_t i = 0; i < mb.colliders.size(); ++i) {
      const bool collides = mb.collides[i];
      w.addCollisionObject(mb.colliders[i].get(),
                           collides ? int(btBroadphaseProxy::DefaultFilter) : 0,
                           collides ? int(btBroadphaseProxy::AllFilter) : 0);
      link_bodies.push_back(world.register_body(mb.colliders[i].get()));
    }
  }

  /// Parent-child pairs and the settings' pairs (both directions).
  void exclude_collisions() {
    auto exclude = [&](int a, int b) {
      mb.colliders[static_cast<std::size_t>(a)]->excluded_links.push_back(bullet_link(b));
      mb.colliders[static_cast<std::size_t>(b)]->excluded_links.push_back(bullet_link(a));
    };
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
      exclude(robot.link_index(robot.joints[j].parent_link), static_cast<int>(j) + 1);
    }
    for (const auto& [a, b] : settings.no_collision_pairs) {
      exclude(robot.link_index(a), robot.link_index(b));
    }
  }

  void add_constraints() {
    btMultiBodyDynamicsWorld& w = *world.world;
    flange = std::make_unique<ArmFlangeConstraint>(mb.body.get());
    w.addMultiBodyConstraint(flange.get());
    for (int joint = 0; joint < joint_count(); ++joint) {
      const JointDescription& jd =
          robot.joints[static_cast<std::size_t>(joint_link[static_cast<std::size_t>(joint)] - 1)];
      drives.push_back(
          std::make_unique<JointDriveConstraint>(mb.body.get(), bullet_of_joint(joint)));
      JointDriveParams& p = drives.back()->params;
      p.effort = jd.effort;
      p.damping = jd.damping;
      p.friction = jd.friction;
      w.addMultiBodyConstraint(drives.back().get());
      if (has_limits(jd)) {
        limits.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(
            mb.body.get(), bullet_of_joint(joint), jd.lower, jd.upper));
        w.addMultiBodyConstraint(limits.back().get());
      }
    }
    apply_servo_settings();
  }

  void apply_servo_settings() {
    for (int joint = 0; joint < joint_count(); ++joint) {
      JointDriveParams& p = drives[static_cast<std::size_t>(joint)]->params;
      p.servo_on = settings.servos_on && settings.servo_method == ServoMethod::implicit_constraint;
      p.kp = gains[static_cast<std::size_t>(joint)].kp;
      p.kd = gains[static_cast<std::size_t>(joint)].kd;
    }
  }

  void reset_joints(const Eigen::VectorXd& q) {
    btMultiBody& b = body();
    for (int joint = 0; joint < joint_count(); ++joint) {
      b.setJointPos(bullet_of_joint(joint), q[joint]);
      b.setJointVel(bullet_of_joint(joint), 0.0);
      drives[static_cast<std::size_t>(joint)]->params.q_target = q[joint];
    }
    refresh_kinematics();
  }

  /// Link frames and collider transforms from the current joint positions.
  void refresh_kinematics() {
    btAlignedObjectArray<btQuaternion> world_to_local;
    btAlignedObjectArray<btVector3> local_origin;
    body().forwardKinematics(world_to_local, local_origin);
    body().updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  }

  /// Explicit servo torques from the start-of-step state (ServoMethod::explicit_torque).
  void before_step(double /*dt_s*/) override {
    if (settings.servo_method != ServoMethod::explicit_torque) return;
    btMultiBody& b = body();
    for (int joint = 0; joint < joint_count(); ++joint) {
      const JointDriveParams& p = drives[static_cast<std::size_t>(joint)]->params;
      const int link = bullet_of_joint(joint);
      double tau = 0.0;
      if (settings.servos_on) {
        tau =
            p.kp * (p.q_target - b.getJointPos(link)) + p.kd * (p.qd_target - b.getJointVel(link));
        tau = std::clamp(tau, -p.effort, p.effort);
      }
      b.addJointTorque(link, tau);
      explicit_effort[joint] = tau;
    }
  }

  Eigen::Isometry3d link_pose(int link) const {
    const int b = bullet_link(link);
    Eigen::Isometry3d T_W_K = Eigen::Isometry3d::Identity();
    T_W_K.linear() = bt::to_eigen(body().localFrameToWorld(b, btMatrix3x3::getIdentity()));
    T_W_K.translation() = bt::to_eigen(body().localPosToWorld(b, btVector3(0, 0, 0)));
    return T_W_K * mb.T_L_K[static_cast<std::size_t>(link)].inverse();
  }

  /// Bullet's Jacobian row of `link` at world point p for (angular, linear) direction weights.
  const std::vector<btScalar>& jacobian_row(int link, const btVector3& p, const btVector3& ang,
                                            const btVector3& lin) const {
    jac_row.assign(static_cast<std::size_t>(6 + body().getNumDofs()), 0.0);
    body().fillConstraintJacobianMultiDof(bullet_link(link), p, ang, lin, jac_row.data(), scratch_r,
                                          scratch_v, scratch_m);
    return jac_row;
  }

  /// Fills the joint columns (n) and base columns (v_Bc, w_B) of the 6 Jacobian rows.
  void jacobian(int link, const Eigen::Vector3d& p_L, Eigen::Matrix<double, 6, Eigen::Dynamic>* J,
                Eigen::Matrix<double, 6, 6>* J_base) const {
    check_link(link);
    const btVector3 p = bt::to_bt(Eigen::Vector3d(link_pose(link) * p_L));
    for (int r = 0; r < 6; ++r) {
      btVector3 e(0, 0, 0);
      e[r % 3] = 1.0;
      const btVector3 zero(0, 0, 0);
      const auto& row = jacobian_row(link, p, r < 3 ? zero : e, r < 3 ? e : zero);
      if (J != nullptr) {
        for (int joint = 0; joint < joint_count(); ++joint) {
          const int dof = body().getLink(bullet_of_joint(joint)).m_dofOffset;
          (*J)(r, joint) = row[static_cast<std::size_t>(6 + dof)];
        }
      }
      if (J_base != nullptr) {
        for (int c = 0; c < 3; ++c) {
          (*J_base)(r, c) = row[static_cast<std::size_t>(3 + c)];  // Bullet: [w, v, qdot]
          (*J_base)(r, 3 + c) = row[static_cast<std::size_t>(c)];
        }
      }
    }
  }

  void check_link(int link) const {
    if (link < 0 || link >= static_cast<int>(robot.links.size())) {
      throw std::invalid_argument("ArticulatedHand: link " + std::to_string(link) +
                                  " out of range [0, " + std::to_string(robot.links.size()) + ")");
    }
  }

  void check_joint(int joint) const {
    if (joint < 0 || joint >= joint_count()) {
      throw std::invalid_argument("ArticulatedHand: joint " + std::to_string(joint) +
                                  " out of range [0, " + std::to_string(joint_count()) + ")");
    }
  }

  void check_size(const Eigen::VectorXd& v, const char* what) const {
    if (v.size() != joint_count()) {
      throw std::invalid_argument(std::string("ArticulatedHand: ") + what + " has " +
                                  std::to_string(v.size()) + " values, expected " +
                                  std::to_string(joint_count()));
    }
  }
};

ArticulatedHand::ArticulatedHand(MultibodyWorld& world, const RobotDescription& robot,
                                 const HandSettings& settings)
    : impl_(std::make_unique<Impl>(world, robot, settings)) {}
ArticulatedHand::~ArticulatedHand() = default;

int ArticulatedHand::num_joints() const { return impl_->joint_count(); }
int ArticulatedHand::num_links() const { return static_cast<int>(impl_->robot.links.size()); }
const std::string& ArticulatedHand::joint_name(int joint) const {
  impl_->check_joint(joint);
  return impl_->joint_names[static_cast<std::size_t>(joint)];
}
int ArticulatedHand::joint_index(const std::string& name) const {
  const auto& names = impl_->joint_names;
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}
int ArticulatedHand::link_index(const std::string& name) const {
  return impl_->robot.link_index(name);
}
BodyId ArticulatedHand::link_body(int link) const {
  impl_->check_link(link);
  return impl_->link_bodies[static_cast<std::size_t>(link)];
}
double ArticulatedHand::mass_kg() const { return impl_->mass_kg; }

void ArticulatedHand::set_flange_target(const Eigen::Isometry3d& T_W_S) {
  impl_->flange->T_W_Bc_target = T_W_S * impl_->settings.T_B_S.inverse() * impl_->T_B_Kb;
}

void ArticulatedHand::set_joint_targets(const Eigen::VectorXd& q_target) {
  impl_->check_size(q_target, "set_joint_targets");
  for (int joint = 0; joint < num_joints(); ++joint) {
    impl_->drives[static_cast<std::size_t>(joint)]->params.q_target = q_target[joint];
  }
}

void ArticulatedHand::set_servo_gains(int joint, const ServoGains& gains) {
  impl_->check_joint(joint);
  if (!(gains.kp >= 0.0) || !(gains.kd >= 0.0)) {
    throw std::invalid_argument("set_servo_gains: kp and kd must be >= 0");
  }
  impl_->gains[static_cast<std::size_t>(joint)] = gains;
  impl_->apply_servo_settings();
}

void ArticulatedHand::set_servos_on(bool on) {
  impl_->settings.servos_on = on;
  impl_->apply_servo_settings();
}

void ArticulatedHand::reset_joint_positions(const Eigen::VectorXd& q) {
  impl_->check_size(q, "reset_joint_positions");
  impl_->reset_joints(q);
}

void ArticulatedHand::read_joints(JointReadings& out) const {
  const Impl& h = *impl_;
  const int n = h.joint_count();
  out.q.resize(n);
  out.qdot.resize(n);
  out.servo_effort.resize(n);
  const double dt = h.world.settings.time_step_s;
  for (int joint = 0; joint < n; ++joint) {
    const int link = h.bullet_of_joint(joint);
    out.q[joint] = h.body().getJointPos(link);
    out.qdot[joint] = h.body().getJointVel(link);
    out.servo_effort[joint] = h.settings.servo_method == ServoMethod::explicit_torque
                                  ? h.explicit_effort[joint]
                                  : h.drives[static_cast<std::size_t>(joint)]->row_effort(
                                        JointDriveConstraint::kServo, dt);
  }
}

JointReadings ArticulatedHand::joints() const {
  JointReadings out;
  read_joints(out);
  return out;
}

Eigen::Isometry3d ArticulatedHand::link_pose_W(int link) const {
  impl_->check_link(link);
  return impl_->link_pose(link);
}

Eigen::Isometry3d ArticulatedHand::base_pose_W() const { return impl_->link_pose(0); }

Eigen::Isometry3d ArticulatedHand::wrist_pose_W() const {
  return impl_->link_pose(0) * impl_->settings.T_B_S;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> ArticulatedHand::jacobian_W(
    int link, const Eigen::Vector3d& p_L) const {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, num_joints());
  impl_->jacobian(link, p_L, &J, nullptr);
  return J;
}

Eigen::Matrix<double, 6, 6> ArticulatedHand::base_jacobian_W(int link,
                                                             const Eigen::Vector3d& p_L) const {
  Eigen::Matrix<double, 6, 6> J;
  impl_->jacobian(link, p_L, nullptr, &J);
  return J;
}

Wrench ArticulatedHand::wrist_wrench() const {
  // The arm pushes the base with f at the base's centre of mass Bc (and torque tau_Bc); the
  // hand pushes the arm with -f and, about the wrist origin S, -(tau_Bc + (c - s) x f).
  const Impl& h = *impl_;
  const double dt = h.world.settings.time_step_s;
  const Eigen::Vector3d f_W = h.flange->force_W(dt);
  const Eigen::Vector3d tau_Bc_W = h.flange->torque_Bc_W(dt);
  const Eigen::Isometry3d T_W_S = wrist_pose_W();
  const Eigen::Vector3d c_W = bt::to_eigen(h.body().getBasePos());
  const Eigen::Matrix3d R_S_W = T_W_S.linear().transpose();
  Wrench w;
  w.f_S = -(R_S_W * f_W);
  w.tau_S = -(R_S_W * (tau_Bc_W + (c_W - T_W_S.translation()).cross(f_W)));
  return w;
}

void ArticulatedHand::link_contacts(int link, std::vector<BodyContact>& out) const {
  impl_->check_link(link);
  impl_->owner.contacts(impl_->link_bodies[static_cast<std::size_t>(link)], out);
}

}  // namespace griplab::engine
