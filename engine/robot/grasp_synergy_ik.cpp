#include "engine/robot/grasp_synergy_ik.h"

#include "engine/robot/articulated_hand.h"
#include "engine/robot/multibody_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace griplab::engine {
namespace {

constexpr int kMaxIterations = 100;
constexpr double kDamping_m = 1e-3;
constexpr int kSagIterations = 4;  // lambda: the step stays bounded near a singular pose

/// A free hand for kinematics: its own world, no gravity needed, servos off.
class SynergySolver {
 public:
  SynergySolver(const HandCardSpec& card, const RobotDescription& robot, const SynergySpec& synergy)
      : card_(card), robot_(robot), world_(WorldSettings{}), hand_(world_, robot, settings(card)) {
    for (std::size_t i = 0; i < card.posture_joints.size(); ++i) {
      card_to_hand_.push_back(hand_.joint_index(card.posture_joints[i]));
    }
    for (const JointDescription& j : robot.joints) {
      if (!j.moves()) continue;
      lower_.push_back(j.lower);
      upper_.push_back(j.upper);
    }
    g_W_ = Eigen::Vector3d(0.0, 0.0, world_.settings().gravity_z_m_s2);
    thumb_ = tip(card.finger_index("thumb"));
    index_ = tip(card.finger_index("index"));
    const Eigen::VectorXd delta = to_hand(card.delta_q_grasp_rad);
    weights_ = Eigen::VectorXd::Zero(delta.size());
    for (const int f : {card.finger_index("thumb"), card.finger_index("index")}) {
      for (const std::string& name : card.fingers[static_cast<std::size_t>(f)].joints) {
        const int j = hand_.joint_index(name);
        weights_[j] = std::abs(delta[j]);
      }
    }
    const std::vector<std::string>& index_joints = card.fingers[static_cast<std::size_t>(card.finger_index("index"))].joints;
    for (const std::string& name : synergy.follow_index) {
      const FingerSpec& f = card.fingers[static_cast<std::size_t>(card.finger_index(name))];
      for (std::size_t k = 0; k < f.joints.size(); ++k) {
        follow_.push_back({hand_.joint_index(f.joints[k]), hand_.joint_index(index_joints[k])});
      }
    }
  }

  [[nodiscard]] Eigen::VectorXd to_hand(const Eigen::VectorXd& card_q) const {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(hand_.num_joints());
    for (std::size_t i = 0; i < card_to_hand_.size(); ++i) q[card_to_hand_[i]] = card_q[static_cast<Eigen::Index>(i)];
    return q;
  }

  /// The thumb-index distance where the servos hold command `q_command` [m].
  [[nodiscard]] double distance_m(const Eigen::VectorXd& q_command) {
    hand_.reset_joint_positions(held_posture(q_command));
    return thumb_index_distance_m(hand_, card_);
  }

  /// Where servos of stiffness kp commanded to `q_command` hold the palm-down hand under
  /// gravity: q = q_command + tau_g(q) / kp, by fixed-point iteration (the sag is small).
  [[nodiscard]] Eigen::VectorXd held_posture(const Eigen::VectorXd& q_command) {
    Eigen::VectorXd q = q_command;
    for (int it = 0; it < kSagIterations; ++it) {
      hand_.reset_joint_positions(q);
      Eigen::VectorXd tau_g = Eigen::VectorXd::Zero(q.size());
      for (int l = 0; l < hand_.num_links(); ++l) {
        const LinkDescription& link = robot_.links[static_cast<std::size_t>(l)];
        if (link.mass_kg <= 0.0) continue;
        tau_g += hand_.jacobian_W(l, link.T_L_I.translation()).topRows<3>().transpose() * (link.mass_kg * g_W_);
      }
      q = q_command + tau_g / card_.servo_kp_Nm_per_rad;
      clamp(q);
    }
    return q;
  }

  /// Moves command `q` until the held thumb-index distance is `size_m`; true when it got there.
  bool solve(double size_m, Eigen::VectorXd& q) {
    for (int it = 0; it < kMaxIterations; ++it) {
      hand_.reset_joint_positions(held_posture(q));
      const Eigen::Vector3d r_W = point_W(index_) - point_W(thumb_);
      const double error_m = size_m - r_W.norm();
      if (std::abs(error_m) < kSynergyTolerance_m) return true;
      const Eigen::RowVectorXd J = (r_W.normalized().transpose() * (jacobian(index_) - jacobian(thumb_)));
      const Eigen::RowVectorXd JW = J.cwiseProduct(weights_.transpose());
      const double JWJ = JW.dot(J) + kDamping_m * kDamping_m;
      q += JW.transpose() * (error_m / JWJ);
      for (const auto& [follower, leader] : follow_) q[follower] = q[leader];
      clamp(q);
    }
    return std::abs(size_m - distance_m(q)) < kSynergyTolerance_m;
  }

 private:
  struct Tip {
    int link = -1;
    Eigen::Vector3d p_L = Eigen::Vector3d::Zero();
  };
  static HandSettings settings(const HandCardSpec& card) {
    HandSettings s;
    s.T_B_S = card.T_B_S;
    s.servos_on = false;
    return s;
  }
  [[nodiscard]] Tip tip(int finger) const {
    const FingerSpec& f = card_.fingers[static_cast<std::size_t>(finger)];
    return {hand_.link_index(f.tip_link), f.T_L_T.translation()};
  }
  [[nodiscard]] Eigen::Vector3d point_W(const Tip& t) const { return hand_.link_pose_W(t.link) * t.p_L; }
  [[nodiscard]] Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian(const Tip& t) const {
    return hand_.jacobian_W(t.link, t.p_L).topRows<3>();
  }
  void clamp(Eigen::VectorXd& q) const {
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      q[j] = std::clamp(q[j], lower_[static_cast<std::size_t>(j)], upper_[static_cast<std::size_t>(j)]);
    }
  }

  const HandCardSpec& card_;
  const RobotDescription& robot_;
  MultibodyWorld world_;
  ArticulatedHand hand_;
  std::vector<int> card_to_hand_;
  std::vector<double> lower_, upper_;
  Tip thumb_, index_;
  Eigen::VectorXd weights_;
  Eigen::Vector3d g_W_ = Eigen::Vector3d::Zero();
  std::vector<std::pair<int, int>> follow_;  // (follower joint, index joint)
};

}  // namespace

double thumb_index_distance_m(const ArticulatedHand& hand, const HandCardSpec& card) {
  const auto sensor_W = [&](const std::string& finger) {
    const FingerSpec& f = card.fingers[static_cast<std::size_t>(card.finger_index(finger))];
    return Eigen::Vector3d(hand.link_pose_W(hand.link_index(f.tip_link)) * f.T_L_T.translation());
  };
  return (sensor_W("index") - sensor_W("thumb")).norm();
}

SynergyPostures solve_grasp_synergy(const HandCardSpec& card, const RobotDescription& robot,
                                    const SynergySpec& synergy) {
  SynergySolver solver(card, robot, synergy);
  Eigen::VectorXd q = solver.to_hand(card.pre_grasp_posture_rad);
  const double open_m = solver.distance_m(q);
  if (!(open_m > synergy.min_size_m + kSynergyStep_m)) {
    throw std::invalid_argument(card.card_file.string() + ": hand.synergies \"" + synergy.name +
                                "\".min_size_m: the pre-grasp's thumb-index distance is only " +
                                std::to_string(open_m) + " m");
  }
  std::vector<double> sizes{open_m};
  std::vector<Eigen::VectorXd> postures{q};
  std::vector<Eigen::VectorXd> held{solver.held_posture(q)};
  for (double g = open_m - kSynergyStep_m; g >= synergy.min_size_m - 1e-12; g -= kSynergyStep_m) {
    if (!solver.solve(g, q)) break;
    sizes.push_back(g);
    postures.push_back(q);
    held.push_back(solver.held_posture(q));
  }
  SynergyPostures out;
  out.sizes_m.assign(sizes.rbegin(), sizes.rend());
  out.postures.assign(postures.rbegin(), postures.rend());
  out.held.assign(held.rbegin(), held.rend());
  out.fingers = {card.finger_index("thumb"), card.finger_index("index")};
  for (const std::string& name : synergy.follow_index) out.fingers.push_back(card.finger_index(name));
  return out;
}

}  // namespace griplab::engine
