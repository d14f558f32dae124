#pragma once
// One trial's physical state for an articulated hand (a hand card, hand_card_spec.h): a
// multibody world (robot/multibody_world.h) with the table, the grasp target resting on it
// and the hand on its arm (robot/articulated_hand.h), behind the Scene interface (scene.h).
//
// Frames:
//   W  world, z up, table top at z = 0; the target starts resting with its centre of mass
//      above the origin (table_placement.h).
//   H  the hand frame of Scene: the hand's base link frame B (its palm). set_hand_target
//      places B; the arm holds the wrist frame S = B * T_B_S.
//   T  fingertip sensor frames (hand_card_spec.h), one per finger, in the card's finger order.
//
// The pre-grasp (TacDexGrasp Algorithm 1 before the squeeze; issue "multi-finger hand"): the
// hand starts in its card's pre-grasp posture with the palm placed from the target's world
// bounds, a top grasp: the grasp centre (the midpoint between the thumb's pad and the mean of
// the other pads, at the pre-grasp posture) on the vertical through the target's centre of mass
// (or, with grasp_centre = bounds, through the centre of its world bounding box) at the grasp height,
// the thumb-to-fingers axis along the target's shorter horizontal extent, and the palm's back
// (z_B) as close to world up as that allows. `grasp_height_m` overrides the height (default:
// the target's centre of mass, at least `kMinGraspHeight_m` so no fingertip starts in the table).
//
// Friction: every fingertip-object contact uses object.mu exactly, object-table object.mu_table,
// hand-table `kHandTableMu`; multibody contacts use the Coulomb cone (multibody_world.h).

#include "engine/object_spec.h"
#include "engine/robot/articulated_hand.h"
#include "engine/robot/hand_card_spec.h"
#include "engine/robot/robot_description.h"
#include "engine/scene.h"
#include "engine/world_settings.h"

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace griplab::engine {

/// An articulated hand as a run loads it once: its card and its robot description.
struct HandModel {
  HandCardSpec card;
  RobotDescription robot;
};

struct HandSceneSpec {
  WorldSettings world;
  ObjectSpec object;
  std::shared_ptr<const HandModel> hand;
  double object_yaw_rad = 0.0;
  double grasp_height_m = -1.0;  ///< grasp centre above the table; -1 = centre of mass
  GraspCentre grasp_centre = GraspCentre::centre_of_mass;
  /// Overrides the automatic pre-grasp: 6 numbers [x, y, z, roll, pitch, yaw], the palm frame
  /// B's origin relative to the target's resting centre of mass (world axes) and its
  /// orientation in the world, R = Rz(yaw) Ry(pitch) Rx(roll); empty = automatic.
  std::vector<double> palm_pose;
  /// The fingers the automatic pre-grasp centres the object between (card finger indices):
  /// the thumb against the mean of the others named; empty = every finger.
  std::vector<int> grasp_fingers;
  /// Overrides both: the palm frame B's world pose (a predicted pre-grasp, grasp/hand_pregrasp.h).
  std::optional<Eigen::Isometry3d> palm_T_W_B;
  /// Other objects on the table, placed around the target (scene_placement.h).
  std::vector<ObjectSpec> others;
  double placement_margin_m = 0.01;    ///< least surface distance between placed objects
  double keep_out_radius_m = 0.12;     ///< no other object within this of the target's axis
  std::uint64_t placement_seed = 0;    ///< the others' yaws and spiral start

  [[nodiscard]] std::vector<std::string> validate() const;
};

/// Why a palm pose override is unusable ("" when it is fine, or empty).
[[nodiscard]] std::string palm_pose_problem(const std::vector<double>& palm_pose);

inline constexpr double kMinGraspHeight_m = 0.03;
inline constexpr double kHandTableMu = 0.5;
inline constexpr std::size_t kMaxOtherObjects = 64;

class HandScene final : public Scene {
 public:
  /// Builds the world. Throws InputError for bad specs or meshes.
  explicit HandScene(const HandSceneSpec& spec);
  ~HandScene() override;

  // Scene. Tactile sensors: the card's fingers, in order.
  void step() override;
  [[nodiscard]] double time_s() const override;
  [[nodiscard]] double time_step_s() const override;
  void set_hand_target(const Eigen::Isometry3d& T_W_H) override;
  [[nodiscard]] Eigen::Isometry3d initial_hand_pose_W() const override;
  [[nodiscard]] Eigen::Isometry3d hand_pose_W() const override;
  [[nodiscard]] int tactile_sensor_count() const override;
  void tactile_contacts(int sensor, std::vector<TactileContact>& out) const override;
  [[nodiscard]] Eigen::Isometry3d tactile_pose_W(int sensor) const override;
  [[nodiscard]] Wrench wrist_wrench() const override;
  [[nodiscard]] BodyState object_state() const override;
  void set_object_mass(double mass_kg) override;
  void apply_object_force(const Eigen::Vector3d& f_W) override;
  [[nodiscard]] double table_normal_force_N() const override;
  [[nodiscard]] std::string failure() const override;
  [[nodiscard]] double physics_wall_s() const override;
  [[nodiscard]] std::vector<BodySurface> body_surfaces() const override;

  // The articulated hand's own commands and state.
  [[nodiscard]] const HandCardSpec& card() const;
  [[nodiscard]] ArticulatedHand& hand();
  [[nodiscard]] const ArticulatedHand& hand() const;
  /// A card posture (in the card's joint order) in the hand's joint order.
  [[nodiscard]] Eigen::VectorXd to_hand_order(const Eigen::VectorXd& card_posture) const;
  /// The other objects, in HandSceneSpec::others order.
  [[nodiscard]] int other_object_count() const;
  [[nodiscard]] BodyState other_object_state(int i) const;
  [[nodiscard]] BodyId other_body(int i) const;
  /// Pose of the target's shape frame O.
  [[nodiscard]] Eigen::Isometry3d object_shape_pose_W() const;
  /// Pose of other object i's shape frame O (object_spec.h: the mesh file's frame, or the
  /// primitive's centre), for geometry queries (distance_geometry.h).
  [[nodiscard]] Eigen::Isometry3d other_object_shape_pose_W(int i) const;
  /// Index of finger `finger`'s tip link in the hand.
  [[nodiscard]] int tip_link(int finger) const;
  /// The world the scene simulates (for a camera's mirror of it, camera/world_mirror.h) and the
  /// target object's body in it.
  [[nodiscard]] const MultibodyWorld& world() const;
  [[nodiscard]] BodyId object_body() const;
  /// The contacts of finger `finger`'s tip link with the target after the last step, read from
  /// the link's side (body_contact.h: normal and friction, world frame). `out` is refilled.
  void tip_contacts(int finger, std::vector<BodyContact>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace griplab::engine
