#pragma once
// A multi-finger hand from a robot description (URDF), simulated as one double-precision
// Featherstone btMultiBody in a MultibodyWorld, held by an arm and driven by joint servos.
// Bullet stays in the implementation; callers see indices, ids and value structs.
//
// Frames:
//   W  world (multibody_world.h).
//   B  the hand's base: the frame of the description's root link (the palm).
//   S  the wrist frame, where the arm's flange and the force/torque sensor are: T_B_S, fixed
//      in B, given by HandSettings.
//   L  any link's URDF frame (robot_description.h).
// Indices: `link` indexes RobotDescription::links (0 = the base, topological order); `joint`
// indexes the n moving joints (revolute, continuous, prismatic) in the description's joint
// order, which is also the order of q, qdot and the Jacobian's columns. Fixed joints have no
// index.
//
// The arm: the base is a floating base held by an ideal arm (arm_flange_constraint.h): six
// bilateral rows that put the wrist frame S exactly on the commanded pose at the end of every
// step. Their impulses are the wrench between arm and hand, which is the wrist F/T reading
// (wrist_wrench, in S, the wrist_load_cell.h convention: the force the HAND exerts ON THE ARM).
// A kinematic base would follow the arm too, but has no reaction to read.
//
// The servos: per joint, tau = kp (q* - q) + kd (qd* - qd), clamped to the joint's effort
// limit (LEAP: 0.95 N m), with gains settable per joint. The method was chosen by measurement
// at dt = 1 ms with the LEAP's gains kp = 3 N m/rad, kd = 0.01 N m s/rad:
//   - explicit torque (addJointTorque, clamped, from the state at the start of the step) is
//     symplectic Euler, stable for one joint of effective inertia I only while kd dt / I < 2
//     and (kp dt^2 + 2 kd dt) / I < 4, i.e. I > 5.75e-6 kg m^2
//     (tests/engine/servo_stability_test.cpp checks Bullet against both closed-form
//     recurrences and the bound). The LEAP's DIP joints have I = 1/(M^-1)_jj = 2.5e-6 kg m^2
//     (kd dt / I = 3.9; largest eigenvalue of kd dt M^-1: 4.0, the open hand, base held).
//     Stepping the LEAP from open to its pre-grasp posture, explicit torque ends in a limit
//     cycle at 196 rad/s held only by the effort clamp when the URDF's damping is removed; the
//     URDF's 0.03 N m s/rad, applied implicitly (below), happens to rescue it;
//   - Bullet's btMultiBodyJointMotor is implicit, but its kp and kd are unitless gains of a
//     hard velocity target (kp (q* - q)/dt + kd (qd* - qd), btMultiBodyJointMotor.cpp): below
//     the effort limit it holds any load with no deflection, so it cannot have kp = 3 N m/rad
//     (the compliance that turns a position command into a grip force), and its torque does
//     not follow the PD law;
//   - the implicit PD row of joint_drive_constraint.h (a btMultiBodyConstraint with the
//     compliance 1/(dt (kp dt + kd)) and the impulse bound effort dt) is the backward-Euler PD
//     law exactly (Bullet matches its recurrence to 1e-9 rad), stable for every inertia, and
//     reports the torque it applied; the same LEAP step settles (|qdot| < 3e-4 rad/s after
//     1.5 s) with or without the URDF damping. It is the default; explicit torque is kept
//     for comparison.
// Joint damping and friction from the URDF are implicit rows too (damping: -d qd' with no
// limit; friction: a zero-velocity row bounded by friction dt), with either servo method.
// Position limits of revolute and prismatic joints are Bullet's btMultiBodyJointLimitConstraint.
//
// Contacts: link_contacts reads the contact points of one link from the world's manifolds
// (multibody_world.h). btMultiBodyConstraintSolver (Bullet 3.24) writes the normal impulse
// AND both lateral friction impulses of multibody contacts back into btManifoldPoint
// (m_appliedImpulse, m_appliedImpulseLateral1/2 in solveGroupCacheFriendlyFinish), so the
// full contact force is read there, as for rigid bodies.
//
// Self-collision: on between links, off between every parent-child pair and between the
// pairs named in HandSettings.
//
// Lifetime: the hand adds itself to `world` and removes itself in its destructor; destroy the
// hand before the world.

#include "engine/robot/body_contact.h"
#include "engine/robot/multibody_world.h"
#include "engine/robot/robot_description.h"
#include "engine/wrist_load_cell.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace griplab::engine {

struct ServoGains {
  double kp = 3.0;   ///< N m/rad (N/m for a prismatic joint); LEAP (MuJoCo Menagerie): 3
  double kd = 0.01;  ///< N m s/rad (N s/m); LEAP: 0.01
};

enum class ServoMethod {
  implicit_constraint,  ///< the implicit PD row (default; see the header comment)
  explicit_torque,      ///< addJointTorque from the start-of-step state (for comparison)
};

struct HandSettings {
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();  ///< initial base pose
  Eigen::Isometry3d T_B_S = Eigen::Isometry3d::Identity();  ///< wrist frame in base frame
  /// Initial joint positions and servo targets [rad or m]; empty = all zero.
  Eigen::VectorXd q0;
  ServoGains gains;  ///< every joint's initial gains
  ServoMethod servo_method = ServoMethod::implicit_constraint;
  bool servos_on = true;
  /// Link pairs (by link name) that never collide, besides parent-child pairs.
  std::vector<std::pair<std::string, std::string>> no_collision_pairs;
  double link_mu = 1.0;  ///< friction coefficient of every link (multibody_world.h)

  /// Every bad field for `robot`, naming it; empty when valid.
  [[nodiscard]] std::vector<std::string> validate(const RobotDescription& robot) const;
};

/// Joint-space readings of the last step, indexed by joint.
struct JointReadings {
  Eigen::VectorXd q;             ///< position [rad or m]
  Eigen::VectorXd qdot;          ///< velocity [rad/s or m/s]
  Eigen::VectorXd servo_effort;  ///< torque the servo applied in the last step [N m or N]
};

class ArticulatedHand final {
 public:
  /// Builds the hand into `world`. Throws InputError for bad settings.
  ArticulatedHand(MultibodyWorld& world, const RobotDescription& robot,
                  const HandSettings& settings);
  ~ArticulatedHand();
  ArticulatedHand(const ArticulatedHand&) = delete;
  ArticulatedHand& operator=(const ArticulatedHand&) = delete;

  [[nodiscard]] int num_joints() const;
  [[nodiscard]] int num_links() const;
  [[nodiscard]] const std::string& joint_name(int joint) const;
  [[nodiscard]] int joint_index(const std::string& name) const;  ///< -1 if none
  [[nodiscard]] int link_index(const std::string& name) const;   ///< -1 if none
  [[nodiscard]] BodyId link_body(int link) const;
  [[nodiscard]] double mass_kg() const;

  // Commands; each takes effect in the next step.
  /// Pose of the wrist frame S that the arm reaches at the end of the next step.
  void set_flange_target(const Eigen::Isometry3d& T_W_S);
  /// Servo targets [rad or m], with target velocity zero.
  void set_joint_targets(const Eigen::VectorXd& q_target);
  void set_servo_gains(int joint, const ServoGains& gains);
  void set_servos_on(bool on);
  /// Moves the joints to `q` at rest (and the servo targets with them), keeping the base.
  void reset_joint_positions(const Eigen::VectorXd& q);

  // Readings of the state after the last step.
  /// Fills `out` (resized on first use only).
  void read_joints(JointReadings& out) const;
  [[nodiscard]] JointReadings joints() const;
  [[nodiscard]] Eigen::Isometry3d link_pose_W(int link) const;
  [[nodiscard]] Eigen::Isometry3d base_pose_W() const;
  [[nodiscard]] Eigen::Isometry3d wrist_pose_W() const;
  /// Geometric Jacobian of point p_L of `link`: rows (v_p, w_link) in world axes, columns the
  /// joints (6 x n), from Bullet's fillConstraintJacobianMultiDof.
  [[nodiscard]] Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian_W(
      int link, const Eigen::Vector3d& p_L) const;
  /// The same rows for the base's twist: columns (v_Bc, w_B), the base's centre-of-mass
  /// velocity and angular velocity in world axes (6 x 6).
  [[nodiscard]] Eigen::Matrix<double, 6, 6> base_jacobian_W(int link,
                                                            const Eigen::Vector3d& p_L) const;
  /// Ideal wrench of the hand on the arm over the last step, wrist frame S, torque about
  /// the origin of S (wrist_load_cell.h).
  [[nodiscard]] Wrench wrist_wrench() const;
  /// Contacts of `link` after the last step (body_contact.h); `out` is cleared and refilled.
  void link_contacts(int link, std::vector<BodyContact>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace griplab::engine
