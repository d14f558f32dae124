#pragma once
// Small URDF robots for the engine/robot tests, written as text and loaded from a temporary
// folder, so every number a test checks is in the test.

#include "engine/robot/robot_description.h"

#include <Eigen/Core>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace griplab::engine::test {

inline std::string xyz(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os.precision(17);
  os << v.x() << " " << v.y() << " " << v.z();
  return os.str();
}

/// Inertia of a solid box of mass m and full extents e about its centre [kg m^2].
inline Eigen::Vector3d box_inertia(double m, const Eigen::Vector3d& e) {
  const Eigen::Vector3d s = e.cwiseProduct(e);
  return m / 12.0 * Eigen::Vector3d(s.y() + s.z(), s.x() + s.z(), s.x() + s.y());
}

/// A link: mass m with its centre of mass at com_L, principal axes along L, and optionally a
/// collision box of full extents `box_m` centred at `box_at_L`.
inline std::string link_xml(const std::string& name, double m, const Eigen::Vector3d& com_L,
                            const Eigen::Vector3d& I_kgm2,
                            const Eigen::Vector3d& box_m = Eigen::Vector3d::Zero(),
                            const Eigen::Vector3d& box_at_L = Eigen::Vector3d::Zero()) {
  std::ostringstream os;
  os.precision(17);
  os << "<link name=\"" << name << "\"><inertial><mass value=\"" << m << "\"/><origin xyz=\""
     << xyz(com_L) << "\"/><inertia ixx=\"" << I_kgm2.x() << "\" ixy=\"0\" ixz=\"0\" iyy=\""
     << I_kgm2.y() << "\" iyz=\"0\" izz=\"" << I_kgm2.z() << "\"/></inertial>";
  if (box_m.minCoeff() > 0.0) {
    os << "<collision><origin xyz=\"" << xyz(box_at_L) << "\"/><geometry><box size=\"" << xyz(box_m)
       << "\"/></geometry></collision>";
  }
  os << "</link>\n";
  return os.str();
}

/// A revolute (or continuous) joint at `origin_P` in the parent frame, no rotation.
inline std::string joint_xml(const std::string& name, const std::string& type,
                             const std::string& parent, const std::string& child,
                             const Eigen::Vector3d& origin_P, const Eigen::Vector3d& axis,
                             double effort_Nm = 5.0, const std::string& extra = "") {
  std::ostringstream os;
  os.precision(17);
  os << "<joint name=\"" << name << "\" type=\"" << type << "\"><parent link=\"" << parent
     << "\"/><child link=\"" << child << "\"/><origin xyz=\"" << xyz(origin_P) << "\"/><axis xyz=\""
     << xyz(axis) << "\"/><limit lower=\"-3\" upper=\"3\" effort=\"" << effort_Nm
     << "\" velocity=\"100\"/>" << extra << "</joint>\n";
  return os.str();
}

inline std::string robot_xml(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"test_hand\">\n" + body + "</robot>\n";
}

/// Writes `text` to a per-process temporary file `name` and loads it.
inline RobotDescription load_urdf_text(const std::string& name, const std::string& text) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("griplab_robot_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << text;
  RobotDescription robot = load_robot_description(file);
  std::filesystem::remove(file);
  return robot;
}

}  // namespace griplab::engine::test
