#include "engine/robot/robot_description.h"

#include "engine/robot/robot_description_check.h"
#include "engine/robot/urdf_geometry.h"
#include "engine/robot/urdf_parse.h"

#include "engine/field_check.h"
#include "engine/input_error.h"

#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

namespace griplab::engine {
namespace {

namespace fs = std::filesystem;

std::string where(const fs::path& urdf) { return "URDF '" + urdf.string() + "'"; }

[[noreturn]] void fail(const fs::path& urdf, const std::vector<std::string>& problems) {
  throw InputError(where(urdf) + ": " + join_problems(problems));
}

std::string read_text(const fs::path& urdf) {
  std::error_code ec;
  if (!fs::is_regular_file(urdf, ec)) {
    fail(urdf, {fs::exists(urdf, ec) ? "not a regular file" : "file not found"});
  }
  std::ifstream in(urdf, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || in.bad()) fail(urdf, {"cannot be read"});
  return text.str();
}

/// urdfdom's rejection, with its messages.
[[noreturn]] void fail_parse(const fs::path& urdf, const UrdfParse& parsed) {
  fail(urdf, {"urdfdom rejected it: " + join_problems(parsed.errors)});
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  const urdf::Rotation& r = pose.rotation;
  T.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  return T;
}

void convert_inertial(const urdf::Link& in, LinkDescription& out) {
  if (!in.inertial) return;
  const urdf::Inertial& i = *in.inertial;
  out.mass_kg = i.mass;
  out.T_L_I = to_isometry(i.origin);
  out.I_I_kgm2 << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
}

LinkDescription convert_link(const urdf::Link& in, UrdfGeometryLoader& meshes,
                             std::vector<std::string>& problems) {
  LinkDescription out;
  out.name = in.name;
  convert_inertial(in, out);
  for (const urdf::CollisionSharedPtr& c : in.collision_array) {
    if (!c || !c->geometry) continue;
    CollisionElement e;
    e.T_L_C = to_isometry(c->origin);
    if (meshes.convert(*c->geometry, in.name, e, problems)) {
      out.collisions.push_back(std::move(e));
    }
  }
  return out;
}

JointKind joint_kind(const urdf::Joint& in, std::vector<std::string>& problems) {
  switch (in.type) {
    case urdf::Joint::REVOLUTE:
      return JointKind::revolute;
    case urdf::Joint::CONTINUOUS:
      return JointKind::continuous;
    case urdf::Joint::PRISMATIC:
      return JointKind::prismatic;
    case urdf::Joint::FIXED:
      return JointKind::fixed;
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
    case urdf::Joint::UNKNOWN:
      break;
  }
  const char* type = in.type == urdf::Joint::FLOATING ? "floating"
                     : in.type == urdf::Joint::PLANAR ? "planar"
                                                      : "unknown";
  problems.push_back("joint '" + in.name + "' has type " + type +
                     ", which is not supported (expected revolute, continuous, prismatic or "
                     "fixed; a hand's floating base is the arm's, not a joint's)");
  return JointKind::fixed;
}

JointDescription convert_joint(const urdf::Joint& in, std::vector<std::string>& problems) {
  JointDescription out;
  out.name = in.name;
  out.kind = joint_kind(in, problems);
  out.parent_link = in.parent_link_name;
  out.child_link = in.child_link_name;
  out.T_P_J = to_isometry(in.parent_to_joint_origin_transform);
  const Eigen::Vector3d axis(in.axis.x, in.axis.y, in.axis.z);
  out.axis_J = axis.norm() > 0.0 ? Eigen::Vector3d(axis.normalized()) : axis;
  if (in.limits && out.moves()) {
    out.effort = in.limits->effort;
    out.velocity = in.limits->velocity;
    if (out.kind != JointKind::continuous) {
      out.lower = in.limits->lower;
      out.upper = in.limits->upper;
    }
  }
  if (in.dynamics) {
    out.damping = in.dynamics->damping;
    out.friction = in.dynamics->friction;
  }
  return out;
}

}  // namespace

int RobotDescription::link_index(const std::string& link) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link) return static_cast<int>(i);
  }
  return -1;
}

int RobotDescription::joint_index(const std::string& joint) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint) return static_cast<int>(i);
  }
  return -1;
}

double RobotDescription::total_mass_kg() const {
  return std::accumulate(links.begin(), links.end(), 0.0,
                         [](double m, const LinkDescription& l) { return m + l.mass_kg; });
}

RobotDescription load_robot_description(const fs::path& urdf) {
  const std::string xml = read_text(urdf);
  // The joints must form a tree before urdfdom reads the file: its message for a loop does
  // not name the joints, and it leaks the half-built model (parent-child shared_ptr cycles).
  const std::optional<UrdfStructure> structure = scan_urdf_structure(xml);
  TreeOrder order;
  if (structure) {
    if (auto problems = order_kinematic_tree(structure->links, structure->joints, order);
        !problems.empty()) {
      fail(urdf, problems);
    }
  }
  const UrdfParse parsed = parse_urdf(xml);
  if (!parsed.model || !structure) fail_parse(urdf, parsed);
  RobotDescription out;
  out.name = parsed.model->getName();
  out.urdf_file = urdf;
  out.root_link = order.root_link;
  std::vector<std::string> problems;
  UrdfGeometryLoader meshes(urdf.parent_path());
  for (const std::string& name : order.links) {
    out.links.push_back(convert_link(*parsed.model->getLink(name), meshes, problems));
  }
  for (const int j : order.joints) {
    const std::string& name = structure->joints[static_cast<std::size_t>(j)].joint;
    out.joints.push_back(convert_joint(*parsed.model->getJoint(name), problems));
  }
  for (std::string& p : check_robot_description(out)) problems.push_back(std::move(p));
  if (!problems.empty()) fail(urdf, problems);
  return out;
}

}  // namespace griplab::engine
