#pragma once
// The one interface a trial loop talks to: a world with a table, one hand on a kinematically
// driven arm, a grasp target and its sensors' ideal signals. Each hand has its own scene
// (pinch_scene.h: the two-pad parallel jaw; an articulated hand from a URDF) and adds the
// commands only it understands (fingers, joints); everything a protocol measures is here.
//
// Frames: W world (z up, table top at z = 0); H the hand frame of the scene's hand; S the
// wrist sensor frame; T each tactile sensor's frame (z out of its surface, towards the object;
// for the pinch pads, the pad frame P of contact_record.h). All readings are ideal (no noise,
// no rate): sensor models (tactile_pad.h, wrist_load_cell.h) are applied by the trial loop.

#include "engine/camera/ray_scene.h"
#include "engine/contact_record.h"
#include "engine/wrench.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace griplab::engine {

/// What a body is to a picture of the scene.
enum class BodyRole { table, target, other_object, hand };

/// One body's surface (frame B) and pose after the last step, for pictures.
struct BodySurface {
  RayBodyGeometry surface_B;
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
  BodyRole role = BodyRole::hand;
};

struct BodyState {
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();  ///< body (centre of mass) pose
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();            ///< centre-of-mass velocity [m/s]
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();            ///< angular velocity [rad/s]
};

class Scene {
 public:
  virtual ~Scene() = default;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Advances one fixed step.
  virtual void step() = 0;
  [[nodiscard]] virtual double time_s() const = 0;
  [[nodiscard]] virtual double time_step_s() const = 0;

  /// Pose of the hand frame H that the arm reaches at the end of the next step.
  virtual void set_hand_target(const Eigen::Isometry3d& T_W_H) = 0;
  [[nodiscard]] virtual Eigen::Isometry3d initial_hand_pose_W() const = 0;
  /// Actual hand frame pose, from the hand's base body.
  [[nodiscard]] virtual Eigen::Isometry3d hand_pose_W() const = 0;

  /// Number of tactile sensors (pads or fingertips), indexed 0..count-1 in the hand's order.
  [[nodiscard]] virtual int tactile_sensor_count() const = 0;
  /// Ideal contacts between tactile sensor `sensor` and the target, from the last step, in
  /// that sensor's frame T. `out` is cleared and refilled (no allocation once it has grown).
  virtual void tactile_contacts(int sensor, std::vector<TactileContact>& out) const = 0;
  /// Pose of tactile sensor `sensor`'s frame T in the world, from the last step.
  [[nodiscard]] virtual Eigen::Isometry3d tactile_pose_W(int sensor) const = 0;
  /// Ideal, untared wrench of the hand on the arm, sensor frame S, from the last step.
  [[nodiscard]] virtual Wrench wrist_wrench() const = 0;

  /// The grasp target's state.
  [[nodiscard]] virtual BodyState object_state() const = 0;
  /// Changes the target's mass (inertia scaled with it), e.g. a cup being filled.
  virtual void set_object_mass(double mass_kg) = 0;
  /// A force on the target's centre of mass during the next step only, world frame [N].
  virtual void apply_object_force(const Eigen::Vector3d& f_W) = 0;
  /// Total normal force the table exerts on the target, from the last step [N].
  [[nodiscard]] virtual double table_normal_force_N() const = 0;

  /// Empty while the simulation is sound; otherwise why it failed (NaN, explosion, tunnelling).
  [[nodiscard]] virtual std::string failure() const = 0;
  /// Wall time spent inside the physics engine's step since construction [s] (benchmarks).
  [[nodiscard]] virtual double physics_wall_s() const = 0;
  /// Every visible body's surface and pose after the last step (camera/ray_scene.h), for
  /// pictures: collision shapes without their margins, and the hand's parts that do not collide.
  [[nodiscard]] virtual std::vector<BodySurface> body_surfaces() const = 0;

 protected:
  Scene() = default;
};

}  // namespace griplab::engine
