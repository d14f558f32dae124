#include "engine/robot/hand_card_spec.h"

#include <algorithm>
#include <set>
#include <sstream>

namespace griplab::engine {
namespace {

class CardCheck final {
 public:
  explicit CardCheck(const HandCardSpec& card) : prefix_(card.card_file.string() + ": ") {}
  void require(bool ok, const std::string& key, const std::string& reason) {
    if (!ok) problems_.push_back(prefix_ + key + ": " + reason);
  }
  [[nodiscard]] std::vector<std::string> problems() && { return std::move(problems_); }

 private:
  std::string prefix_;
  std::vector<std::string> problems_;
};

bool has_link(const RobotDescription& robot, const std::string& name) {
  return robot.link_index(name) >= 0;
}

void check_posture(CardCheck& c, const RobotDescription& robot, const HandCardSpec& card,
                   const std::string& key, const Eigen::VectorXd& q, bool is_direction) {
  if (q.size() != static_cast<Eigen::Index>(card.posture_joints.size())) {
    c.require(false, key, "has " + std::to_string(q.size()) + " values, hand.joints names " +
                              std::to_string(card.posture_joints.size()));
    return;
  }
  for (std::size_t i = 0; i < card.posture_joints.size(); ++i) {
    const double x = q[static_cast<Eigen::Index>(i)];
    const int j = robot.joint_index(card.posture_joints[i]);
    if (!std::isfinite(x)) c.require(false, key, "value " + std::to_string(i) + " is not finite");
    if (j < 0 || is_direction) continue;
    const JointDescription& joint = robot.joints[static_cast<std::size_t>(j)];
    std::ostringstream why;
    why << "joint \"" << joint.name << "\" = " << x << " is outside its limits [" << joint.lower
        << ", " << joint.upper << "]";
    c.require(x >= joint.lower - 1e-9 && x <= joint.upper + 1e-9, key, why.str());
  }
}

void check_fingers(CardCheck& c, const RobotDescription& robot, const HandCardSpec& card) {
  c.require(!card.fingers.empty(), "hand.fingers", "a hand needs at least one finger");
  for (const FingerSpec& f : card.fingers) {
    const std::string key = "hand.fingers \"" + f.name + "\"";
    c.require(has_link(robot, f.tip_link), key + ".tip_link",
              "\"" + f.tip_link + "\" is not a link of " + robot.urdf_file.string());
    for (const std::string& j : f.joints) {
      c.require(robot.joint_index(j) >= 0, key + ".joints",
                "\"" + j + "\" is not a joint of " + robot.urdf_file.string());
    }
    c.require(f.sensor_radius_m > 0.0 && f.sensor_radius_m < 0.1, key + ".sensor_radius_m",
              "must be in (0, 0.1)");
  }
}

void check_synergies(CardCheck& c, const HandCardSpec& card) {
  std::set<std::string> seen;
  for (const SynergySpec& s : card.synergies) {
    const std::string key = "hand.synergies \"" + s.name + "\"";
    c.require(seen.insert(s.name).second, key, "is named twice");
    c.require(card.finger_index("thumb") >= 0 && card.finger_index("index") >= 0, key,
              "a synergy needs fingers named \"thumb\" and \"index\"");
    c.require(s.min_size_m > 0.0 && s.min_size_m < 0.5, key + ".min_size_m", "must be in (0, 0.5)");
    const int index = card.finger_index("index");
    for (const std::string& name : s.follow_index) {
      const int f = card.finger_index(name);
      c.require(f >= 0 && name != "thumb" && name != "index", key + ".follow_index",
                "\"" + name + "\" is not a finger other than the thumb and the index");
      if (f < 0 || index < 0) continue;
      c.require(card.fingers[static_cast<std::size_t>(f)].joints.size() ==
                    card.fingers[static_cast<std::size_t>(index)].joints.size(),
                key + ".follow_index", "\"" + name + "\" has not as many joints as the index finger");
    }
  }
}

}  // namespace

int HandCardSpec::finger_index(const std::string& finger) const {
  for (std::size_t i = 0; i < fingers.size(); ++i) {
    if (fingers[i].name == finger) return static_cast<int>(i);
  }
  return -1;
}

const SynergySpec* HandCardSpec::synergy(const std::string& type) const {
  for (const SynergySpec& s : synergies) {
    if (s.name == type) return &s;
  }
  return nullptr;
}

std::vector<std::string> HandCardSpec::validate(const RobotDescription& robot) const {
  CardCheck c(*this);
  c.require(base_link == robot.root_link, "hand.base_link",
            "\"" + base_link + "\" is not the root link \"" + robot.root_link + "\" of " +
                robot.urdf_file.string());
  c.require(effort_limit_Nm > 0.0 && std::isfinite(effort_limit_Nm), "hand.effort_limit_Nm",
            "must be > 0");
  c.require(servo_kp_Nm_per_rad > 0.0 && std::isfinite(servo_kp_Nm_per_rad),
            "hand.servo_kp_Nm_per_rad", "must be > 0");
  c.require(servo_kd_Nm_s_per_rad >= 0.0 && std::isfinite(servo_kd_Nm_s_per_rad),
            "hand.servo_kd_Nm_s_per_rad", "must be >= 0");
  std::set<std::string> seen;
  for (const std::string& j : posture_joints) {
    c.require(robot.joint_index(j) >= 0, "hand.joints", "\"" + j + "\" is not a joint of " +
                                                            robot.urdf_file.string());
    c.require(seen.insert(j).second, "hand.joints", "\"" + j + "\" is named twice");
  }
  check_posture(c, robot, *this, "hand.open_posture_rad", open_posture_rad, false);
  check_posture(c, robot, *this, "hand.pre_grasp_posture_rad", pre_grasp_posture_rad, false);
  check_posture(c, robot, *this, "hand.delta_q_grasp_rad", delta_q_grasp_rad, true);
  for (const auto& [a, b] : self_collision_exclude) {
    c.require(has_link(robot, a) && has_link(robot, b), "hand.self_collision_exclude",
              "[\"" + a + "\", \"" + b + "\"] names a link that " + robot.urdf_file.string() +
                  " does not have");
  }
  check_fingers(c, robot, *this);
  check_synergies(c, *this);
  return std::move(c).problems();
}

}  // namespace griplab::engine
