#pragma once
// What an object is: geometry, mass, friction, damage model (SPEC §4). Built once from an
// object card (experiments/object_card.h) or from `--set object.*`, shared by many trials.

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace griplab::engine {

enum class ShapeKind {
  box,       ///< `size_m` = full edge lengths along x, y, z
  sphere,    ///< `size_m[0]` = radius
  cylinder,  ///< axis z; `size_m[0]` = radius, `size_m[2]` = height
  mesh,      ///< `mesh_file`, scaled by `mesh_scale_to_m`
};

/// How a mesh becomes a collision shape. Primitives ignore it.
enum class MeshCollision {
  convex_hull,    ///< one simplified convex hull (fast; fills concavities)
  decomposition,  ///< approximate convex decomposition (HACD), so pads can touch inner walls
};

/// Where the pinch grasps the object, unless the scene fixes a height.
enum class GraspHeight {
  centre_of_mass,  ///< the grasp axis passes at the centre of mass's height
  widest,          ///< at the height where the object is widest along the pinch axis (LGC:
                   ///< "antipodal across the point where the object had maximum radius")
};

/// Where an articulated hand's automatic top grasp centres the hand horizontally
/// (hand_scene.h).
enum class GraspCentre {
  centre_of_mass,  ///< over the object's centre of mass (what a card gives)
  bounds,          ///< over the centre of its bounding box (what a camera could see)
};

/// Damage criterion of a fragile object (LGC: "visible, permanent deformation").
enum class DamageKind {
  none,          ///< never damaged
  normal_force,  ///< damaged once any pad's normal force exceeds `damage_threshold_N`
};

struct PreparedMesh;  // prepared_mesh.h

struct ObjectSpec {
  std::string name = "object";
  ShapeKind shape = ShapeKind::box;
  Eigen::Vector3d size_m{0.05, 0.05, 0.05};
  std::filesystem::path mesh_file;
  double mesh_scale_to_m = 1.0;
  MeshCollision mesh_collision = MeshCollision::convex_hull;
  /// Per convex hull. A single convex hull (MeshCollision::convex_hull) additionally keeps the
  /// corners of the full hull's resting face (resting_face.h).
  int hull_max_vertices = 64;

  double mass_kg = 0.1;
  /// Centre of mass relative to the geometric (uniform-density) centroid, in the shape frame.
  Eigen::Vector3d com_offset_m = Eigen::Vector3d::Zero();
  /// A further centre-of-mass offset per shape axis, as a fraction of the shape's half-extent
  /// along that axis (half of its bounding box in O: box size / 2; sphere r, r, r; cylinder
  /// r, r, h / 2; mesh: its vertices' bounds), each in [-0.5, 0.5]: three scalars that
  /// [random] can draw relative to the object's size.
  Eigen::Vector3d com_offset_fraction = Eigen::Vector3d::Zero();

  /// The whole offset of the centre of mass from the centroid, O axes [m], for a shape of
  /// half-extent `half_extent_O`.
  [[nodiscard]] Eigen::Vector3d com_offset_O(const Eigen::Vector3d& half_extent_O) const {
    return com_offset_m + com_offset_fraction.cwiseProduct(half_extent_O);
  }
  double mu = 0.5;                     ///< finger-object (static) friction coefficient, exact
  double mu_table = 0.5;               ///< object-table friction coefficient, exact
  /// Kinetic finger-object coefficient, used while a contact slides; negative = `mu`. Its
  /// ratio to `mu` also scales the object-table coefficient while sliding.
  double mu_kinetic = -1.0;
  double restitution = 0.0;
  /// Rolling resistance of the object against the table and the pads, as a length: the
  /// largest rolling torque of a contact is N x this length (a soft object's or table's
  /// indentation lever arm). Keeps scans of round objects (fruit, balls), whose simplified
  /// hulls rest on a small facet or an edge, from rocking or creeping away; the default 0.1 mm
  /// is far below any object's size. It must be > 0 while the pads are elastic
  /// (hand.pad_modulus_Pa > 0): Bullet 3.24 creates a contact's twisting-friction row only
  /// when its rolling coefficient is positive. Set exactly on both pairs (contact_solver.h).
  double rolling_friction_m = 1e-4;
  /// Radius of curvature of the object where the pads touch it, for the Hertzian twist arm
  /// (contact_patch.h) [m]; 0 = half the object's width along the closing axis.
  double contact_radius_m = 0.0;

  DamageKind damage = DamageKind::none;
  double damage_threshold_N = 0.0;
  /// The damage criterion sees the pad normal force averaged over this window, so a
  /// millisecond impact does not count as a crushing grip (default: one 50 Hz pad period).
  double damage_window_s = 0.02;
  GraspHeight grasp_at = GraspHeight::centre_of_mass;
  /// Largest slide relative to the hand after lift start that still counts as held.
  double slip_tolerance_m = 0.005;
  /// The mesh's geometry, loaded and decomposed once per run (prepared_mesh.h) for every spec
  /// with the same prepared_mesh_key; null: each scene prepares its own.
  std::shared_ptr<const PreparedMesh> prepared_mesh;

  /// Every bad field, as "object.<key> = <value>: <expected>"; empty when valid.
  [[nodiscard]] std::vector<std::string> validate() const;
};

}  // namespace griplab::engine
