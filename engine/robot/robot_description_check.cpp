#include "engine/robot/robot_description_check.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <map>
#include <sstream>

namespace griplab::engine {
namespace {

// Relative tolerance of the symmetry and triangle-inequality checks (URDF numbers are
// printed with a few digits, so a thin rod's moments may tie up to rounding).
constexpr double kInertiaRelativeTolerance = 1e-6;

std::string str(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

std::string link_who(const LinkDescription& l) { return "link '" + l.name + "'"; }
std::string joint_who(const JointDescription& j) { return "joint '" + j.name + "'"; }

/// Mass of each link's rigid group: the links joined to it through fixed joints.
std::map<std::string, double> rigid_group_mass(const RobotDescription& robot) {
  std::map<std::string, std::string> group;  // link -> the group's topmost link
  group[robot.links.front().name] = robot.links.front().name;
  for (const JointDescription& j : robot.joints) {
    group[j.child_link] = j.moves() ? j.child_link : group[j.parent_link];
  }
  std::map<std::string, double> mass_of_top;
  for (const LinkDescription& l : robot.links) mass_of_top[group[l.name]] += l.mass_kg;
  std::map<std::string, double> out;
  for (const LinkDescription& l : robot.links) out[l.name] = mass_of_top[group[l.name]];
  return out;
}

void check_mass(const RobotDescription& robot, std::vector<std::string>& problems) {
  const std::map<std::string, double> group_mass = rigid_group_mass(robot);
  std::map<std::string, const JointDescription*> parent_joint;
  std::map<std::string, int> moving_children;
  for (const JointDescription& j : robot.joints) {
    parent_joint[j.child_link] = &j;
    if (j.moves()) ++moving_children[j.parent_link];
  }
  for (const LinkDescription& l : robot.links) {
    if (!(l.mass_kg >= 0.0)) {
      problems.push_back(link_who(l) + ": mass " + str(l.mass_kg) + " kg must be >= 0");
    } else if (l.mass_kg == 0.0 && !l.I_I_kgm2.isZero()) {
      problems.push_back(link_who(l) +
                         ": mass 0 kg with a non-zero inertia (a link with "
                         "inertia needs a positive mass)");
    } else if (l.mass_kg == 0.0 && group_mass.at(l.name) <= 0.0) {
      const JointDescription* pj = parent_joint.count(l.name) ? parent_joint[l.name] : nullptr;
      if (pj != nullptr && pj->moves()) {
        problems.push_back(link_who(l) + ": mass 0 kg, but it is moved by " + joint_who(*pj) +
                           " (a moving link needs a positive mass)");
      } else if (moving_children[l.name] > 0) {
        problems.push_back(link_who(l) +
                           ": mass 0 kg, but it carries links that move (it "
                           "needs a positive mass)");
      } else if (pj == nullptr) {
        problems.push_back(link_who(l) +
                           ": mass 0 kg on the root link and its fixed "
                           "children (the hand's floating base needs a positive mass)");
      }
    }
    if (l.mass_kg > 0.0) {
      for (std::string& p : check_inertia(l.I_I_kgm2, link_who(l))) problems.push_back(p);
    }
  }
}

void check_joint(const JointDescription& j, std::vector<std::string>& problems) {
  const std::string who = joint_who(j);
  if (j.moves() && !(std::abs(j.axis_J.norm() - 1.0) < 1e-9)) {
    problems.push_back(who + ": axis must be a non-zero vector");
  }
  if (j.kind == JointKind::revolute || j.kind == JointKind::prismatic) {
    if (!(j.lower <= j.upper)) {
      problems.push_back(who + ": lower limit " + str(j.lower) + " > upper limit " + str(j.upper));
    }
  }
  if (j.moves()) {
    if (!(j.effort > 0.0)) {
      problems.push_back(who + ": effort limit " + str(j.effort) + " must be > 0");
    }
    if (!(j.velocity > 0.0)) {
      problems.push_back(who + ": velocity limit " + str(j.velocity) + " must be > 0");
    }
  }
  if (!(j.damping >= 0.0)) problems.push_back(who + ": damping " + str(j.damping) + " < 0");
  if (!(j.friction >= 0.0)) problems.push_back(who + ": friction " + str(j.friction) + " < 0");
}

}  // namespace

std::vector<std::string> check_inertia(const Eigen::Matrix3d& I, const std::string& who) {
  std::vector<std::string> problems;
  const double scale = I.cwiseAbs().maxCoeff();
  if (!I.allFinite() ||
      !((I - I.transpose()).cwiseAbs().maxCoeff() <= kInertiaRelativeTolerance * scale)) {
    return {who + ": inertia is not a finite symmetric matrix"};
  }
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  std::ostringstream moments_os;
  moments_os.precision(9);
  moments_os << "(" << m[0] << ", " << m[1] << ", " << m[2] << ")";
  const std::string moments = moments_os.str();
  if (!(m[0] > 0.0)) {
    problems.push_back(who + ": inertia is not positive definite (principal moments " + moments +
                       " kg m^2)");
  } else if (m[2] > (m[0] + m[1]) * (1.0 + kInertiaRelativeTolerance)) {
    problems.push_back(who + ": principal moments " + moments +
                       " kg m^2 break the triangle inequality (the largest exceeds the sum of "
                       "the other two: no mass distribution has this inertia)");
  }
  return problems;
}

std::vector<std::string> check_robot_description(const RobotDescription& robot) {
  std::vector<std::string> problems;
  check_mass(robot, problems);
  for (const JointDescription& j : robot.joints) check_joint(j, problems);
  return problems;
}

}  // namespace griplab::engine
