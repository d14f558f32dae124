#pragma once
// Internal to engine/robot/ (exposes urdfdom types): the two readings of a URDF's text that
// robot_description.cpp combines.
//
// urdfdom reports its errors through console_bridge's process-wide log instead of an
// exception; parse_urdf captures them (serialized under a mutex, since the log handler is
// global) so they can be quoted in an InputError instead of being printed to stderr.

#include "engine/robot/kinematic_tree.h"

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <optional>
#include <string>
#include <vector>

namespace griplab::engine {

struct UrdfParse {
  urdf::ModelInterfaceSharedPtr model;  ///< null when urdfdom rejected the text
  std::vector<std::string> errors;      ///< urdfdom's error messages, in order
};

[[nodiscard]] UrdfParse parse_urdf(const std::string& xml);

/// The link names and joints of a URDF, in file order, read with TinyXML: what urdfdom keeps
/// only in name-sorted maps, and loses altogether when it rejects the tree.
struct UrdfStructure {
  std::vector<std::string> links;
  std::vector<JointEdge> joints;
};

/// Nothing when the text is not XML or has no <robot> element.
[[nodiscard]] std::optional<UrdfStructure> scan_urdf_structure(const std::string& xml);

}  // namespace griplab::engine
