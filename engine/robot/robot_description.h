#pragma once
// A robot description (links, joints, collision geometry, inertia) read from a URDF file, as
// plain griplab values: no Bullet and no urdfdom types past this header.
//
// Frames, named as in the URDF specification:
//   L  a link's frame (the child frame of its parent joint; the root's frame is the model's).
//   I  a link's inertial frame: origin at the centre of mass, axes those of <inertial><origin>.
//   C  a collision element's frame (<collision><origin>); boxes, spheres and cylinders are
//      centred on it, and a cylinder's axis is z_C (URDF convention).
//   P  the parent link's frame of a joint; J the joint frame (<joint><origin>, in P). At zero
//      joint position the child link's frame L coincides with J; a revolute joint at position
//      q rotates L about axis_J by q (right hand), a prismatic joint translates it by q.
//
// Units: SI (m, kg, kg m^2, rad, N, N m, m/s, rad/s). Joint effort, velocity, damping and
// friction are per the joint's kind: N m, rad/s, N m s/rad, N m for revolute and continuous
// joints; N, m/s, N s/m, N for prismatic joints.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace griplab::engine {

enum class CollisionKind { box, sphere, cylinder, mesh };

struct CollisionElement {
  CollisionKind kind = CollisionKind::box;
  Eigen::Isometry3d T_L_C = Eigen::Isometry3d::Identity();  ///< element frame in link frame
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();     ///< full extents along x_C, y_C, z_C
  double radius_m = 0.0;                                    ///< sphere, cylinder
  double length_m = 0.0;                                    ///< cylinder, along z_C
  std::filesystem::path mesh_file;  ///< resolved against the URDF's folder (mesh only)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();  ///< per axis, file units to m
  /// Vertices of the (simplified) convex hull of the scaled mesh, frame C [m] (mesh only).
  std::vector<Eigen::Vector3d> hull_points_C;
};

struct LinkDescription {
  std::string name;
  double mass_kg = 0.0;  ///< 0 for a link without <inertial> (a pure frame)
  Eigen::Isometry3d T_L_I = Eigen::Isometry3d::Identity();  ///< inertial frame in link frame
  /// Inertia tensor about the centre of mass, in inertial-frame axes [kg m^2].
  Eigen::Matrix3d I_I_kgm2 = Eigen::Matrix3d::Zero();
  std::vector<CollisionElement> collisions;
};

enum class JointKind { revolute, continuous, prismatic, fixed };

struct JointDescription {
  std::string name;
  JointKind kind = JointKind::fixed;
  std::string parent_link;
  std::string child_link;
  Eigen::Isometry3d T_P_J = Eigen::Isometry3d::Identity();  ///< joint frame in parent frame
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitX();        ///< unit axis, joint frame
  /// Position limits [rad or m]; infinite for continuous and fixed joints.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  /// Actuator limits [N m or N; rad/s or m/s]; infinite when the URDF gives none
  /// (continuous joints without <limit>, fixed joints).
  double effort = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double damping = 0.0;   ///< viscous joint damping, <dynamics damping>
  double friction = 0.0;  ///< Coulomb joint friction, <dynamics friction>

  /// True for the kinds with one degree of freedom (all but fixed).
  [[nodiscard]] bool moves() const { return kind != JointKind::fixed; }
};

struct RobotDescription {
  std::string name;
  std::filesystem::path urdf_file;
  std::string root_link;
  /// Topological order: every link after its parent; links[0] is the root. Siblings keep the
  /// order of their joints in the file.
  std::vector<LinkDescription> links;
  /// joints[i] is the parent joint of links[i + 1], so joints are in topological order too.
  std::vector<JointDescription> joints;

  /// Index into `links`, or -1.
  [[nodiscard]] int link_index(const std::string& name) const;
  /// Index into `joints`, or -1.
  [[nodiscard]] int joint_index(const std::string& name) const;
  /// Sum of the link masses [kg].
  [[nodiscard]] double total_mass_kg() const;
};

/// Reads `urdf` with urdfdom, checks it and loads its collision meshes (engine/mesh_import,
/// reduced to a convex hull of at most `kMaxHullVertices` vertices).
///
/// Throws griplab::InputError, whose message names the file, the link or joint concerned and
/// the reason, when: the file is missing or unreadable; the XML is malformed or urdfdom
/// rejects it (urdfdom's own messages are quoted); a joint names a missing link; a link has
/// two parent joints or the joints form a kinematic loop; a joint type is unknown or not
/// supported (floating, planar); a mesh file is missing or unusable; a mass is negative, or
/// zero on a link that has inertia, is moved by a joint or has children that move; an inertia
/// is not positive definite or its principal moments break the triangle inequality; a joint's
/// lower limit exceeds its upper limit; an effort or velocity limit is not positive.
[[nodiscard]] RobotDescription load_robot_description(const std::filesystem::path& urdf);

/// Upper bound on the vertices of each collision mesh's hull.
inline constexpr int kMaxHullVertices = 64;

}  // namespace griplab::engine
