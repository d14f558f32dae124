#pragma once
// An articulated hand as its card describes it (assets/hands/NAME.toml; README, "Hands"):
// the robot file, where the wrist and the fingertip sensors are, the servos, and the postures
// a grasp uses. Plain values; the card is read by experiments/hand_card.h and checked against
// the robot description here.
//
// Frames: B the base link's frame (the description's root link); S the wrist F/T frame, fixed
// in B; L a fingertip link's frame; T a fingertip sensor's frame, fixed in L: origin at the
// centre of the pad surface, z_T its outward normal (from the finger towards the object),
// x_T along the finger towards the tip.

#include "engine/robot/robot_description.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace griplab::engine {

struct FingerSpec {
  std::string name;                 ///< "index", "thumb", ...
  std::vector<std::string> joints;  ///< the finger's joints, base to tip
  std::string tip_link;
  Eigen::Isometry3d T_L_T = Eigen::Isometry3d::Identity();  ///< sensor frame in tip link
  double sensor_radius_m = 0.01;    ///< radius of the pad's sensing region
};

/// One grasp type of a synergy controller (robot/grasp_synergy_ik.h): the thumb and the index
/// finger close on each other by inverse kinematics, the fingers in `follow_index` copy the
/// index finger's joints slot by slot (their joint lists in the same order), the others keep
/// the pre-grasp posture.
struct SynergySpec {
  std::string name;                      ///< "pinch", "tripod", "power"
  std::vector<std::string> follow_index;  ///< finger names
  double min_size_m = 0.02;              ///< smallest thumb-index distance solved [m]
};

struct HandCardSpec {
  std::string name;
  std::filesystem::path card_file;  ///< for messages
  std::filesystem::path urdf_file;  ///< resolved against the card's folder
  std::string base_link;
  Eigen::Isometry3d T_B_S = Eigen::Isometry3d::Identity();  ///< wrist frame in base frame
  double effort_limit_Nm = 0.95;
  double servo_kp_Nm_per_rad = 3.0;
  double servo_kd_Nm_s_per_rad = 0.01;
  /// Joint names in the order of every posture vector below.
  std::vector<std::string> posture_joints;
  Eigen::VectorXd open_posture_rad;
  Eigen::VectorXd pre_grasp_posture_rad;
  Eigen::VectorXd delta_q_grasp_rad;  ///< closing direction, per unit squeeze step
  std::vector<std::pair<std::string, std::string>> self_collision_exclude;
  std::vector<FingerSpec> fingers;
  std::vector<SynergySpec> synergies;  ///< [[hand.synergies]]; none for a hand without

  /// Index of the finger named `name` in `fingers`, or -1.
  [[nodiscard]] int finger_index(const std::string& name) const;
  /// The synergy named `name`, or null.
  [[nodiscard]] const SynergySpec* synergy(const std::string& name) const;

  /// Every inconsistency with `robot`, as "<card>: <key>: <reason>": unknown links and
  /// joints, postures outside the joint limits, vectors of the wrong length, non-positive
  /// gains. Empty when the card fits the robot.
  [[nodiscard]] std::vector<std::string> validate(const RobotDescription& robot) const;
};

}  // namespace griplab::engine
