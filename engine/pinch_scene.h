#pragma once
// One trial's physical state: a Bullet world with a table, an object resting on it and a
// two-finger parallel gripper on a kinematically driven arm (SPEC §1, §3).
//
// Spec vs state: everything here changes during the trial; the specs it is built from do not.
// Bullet stays inside this file's implementation: callers see value structs only.
//
// Frames:
//   W  world, z up, table top at z = 0; the object starts resting with its centroid above
//      the origin.
//   H  hand frame (hand_spec.h): origin midway between the pad surfaces.
//   S  wrist sensor frame: H moved up along z_H to the palm's wrist mount.
//   P  pad frames (contact_record.h), fixed to each finger. Pad 0 is the left pad (at -x_H,
//      closing along +x_H), pad 1 the right pad.
//
// Fingers are driven one of two ways. `close`/`open`: a velocity motor on the prismatic joint
// moves the finger at the hand's closing speed, with its force limited to the command (close)
// or the motor limit (open). `force`: an ideal force source pushes each finger towards the
// object with exactly the commanded grip. The two actuator reactions on the palm are equal,
// opposite and on one line, so they cancel and are not applied.

#include "engine/camera/ray_scene.h"
#include "engine/hand_spec.h"
#include "engine/object_spec.h"
#include "engine/scene.h"
#include "engine/world_settings.h"

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace griplab::engine {

/// A pre-grasp chosen for the jaw (grasp/pinch_grasp.h): the hand frame H, level (z_H up), its
/// closing axis x_H across the object, and the gap between the pad surfaces.
struct PinchPregrasp {
  Eigen::Isometry3d T_W_H = Eigen::Isometry3d::Identity();
  double opening_m = 0.0;
};

struct SceneSpec {
  WorldSettings world;
  ObjectSpec object;
  HandSpec hand;
  double object_yaw_rad = 0.0;       ///< initial rotation of the object about world z
  /// Height of the grasp axis above the table; negative = at the object's centre of mass.
  double grasp_height_m = -1.0;
  double hand_clearance_m = 0.01;    ///< initial gap between each pad and the object's bounds
  /// Overrides the automatic pre-grasp (at the centre of mass, closing along world x, the pads
  /// hand_clearance_m outside the object's bounds).
  std::optional<PinchPregrasp> pregrasp;

  /// Every bad field of the world, object and hand, and of their combination; empty when
  /// valid.
  [[nodiscard]] std::vector<std::string> validate() const;
};

enum class FingerMode { open, close, force };

struct FingerCommand {
  FingerMode mode = FingerMode::open;
  double grip_N = 0.0;  ///< force limit while closing; exact force in `force` mode
};

/// What the scene computed about the object when it was built.
struct ObjectGeometry {
  double volume_m3 = 0.0;
  Eigen::Vector3d half_extent_W = Eigen::Vector3d::Zero();  ///< of the initial world AABB
  double grasp_height_m = 0.0;       ///< resolved height of the grasp axis above the table
  double initial_opening_m = 0.0;    ///< resolved initial gap between the pads
  int collision_parts = 1;           ///< convex pieces of the collision shape
};

class PinchScene final : public Scene {
 public:
  /// Builds the world. Throws InputError for bad specs or meshes.
  explicit PinchScene(const SceneSpec& spec);
  ~PinchScene() override;

  // Scene. Tactile sensors: 0 the left pad, 1 the right pad (frames P, contact_record.h).
  void step() override;
  [[nodiscard]] double time_s() const override;
  [[nodiscard]] double time_step_s() const override;
  void set_hand_target(const Eigen::Isometry3d& T_W_H) override;
  [[nodiscard]] Eigen::Isometry3d initial_hand_pose_W() const override;
  [[nodiscard]] Eigen::Isometry3d hand_pose_W() const override;
  [[nodiscard]] int tactile_sensor_count() const override { return 2; }
  void tactile_contacts(int sensor, std::vector<TactileContact>& out) const override;
  [[nodiscard]] Eigen::Isometry3d tactile_pose_W(int sensor) const override;
  [[nodiscard]] Wrench wrist_wrench() const override;
  [[nodiscard]] BodyState object_state() const override;
  void set_object_mass(double mass_kg) override;
  void apply_object_force(const Eigen::Vector3d& f_W) override;
  [[nodiscard]] double table_normal_force_N() const override;
  [[nodiscard]] std::string failure() const override;
  [[nodiscard]] double physics_wall_s() const override;
  /// The table, the object, the pads (and shear-compliant pads' fingers) and the palm.
  [[nodiscard]] std::vector<BodySurface> body_surfaces() const override;

  // The parallel jaw's own commands and state.
  void command_fingers(const FingerCommand& command);
  /// A torque on the object during the next step only, world frame [N m]; applied as its
  /// angular impulse at the start of the step (pinch_scene.cpp says why).
  void apply_object_torque(const Eigen::Vector3d& tau_W);
  [[nodiscard]] const ObjectGeometry& object_geometry() const;
  /// Gap between the two pad surfaces [m].
  [[nodiscard]] double finger_opening_m() const;
  /// The target object's collision surface in its body frame (its pose: object_state().T_W_B),
  /// for a camera's view of the scene.
  [[nodiscard]] RayBodyGeometry object_surface_B() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace griplab::engine
