#pragma once
// The two-finger parallel pinch gripper (SPEC §3, issue "simulation core").
//
// Hand frame H: origin midway between the two pad surfaces, x from the left pad towards the
// right pad (the closing axis of the left finger), z up when the hand is level. The palm sits
// `finger_length_m` above the pads; the fingers slide along x on prismatic joints.
//
// Each pad is one convex box; its `taxels_y` x `taxels_z` taxel grid is a sensor model over the
// pad's contact points (pinch_scene.h), not a set of bodies.

#include <string>
#include <vector>

namespace griplab::engine {

struct HandSpec {
  double palm_mass_kg = 0.4;
  double finger_mass_kg = 0.05;
  double finger_length_m = 0.10;       ///< palm underside to pad centre
  double max_opening_m = 0.14;         ///< largest gap between the pad surfaces
  double pad_width_m = 0.024;          ///< pad extent along hand y
  double pad_height_m = 0.024;         ///< pad extent along hand z
  double pad_thickness_m = 0.004;
  int taxels_y = 3;                    ///< taxel columns across the pad width
  int taxels_z = 3;                    ///< taxel rows across the pad height
  /// Young's modulus of the pads' elastomer [Pa]: a curved object pressed into the pad makes
  /// a Hertzian patch whose twisting friction grows with N^(1/3) (contact_patch.h; the
  /// elastomer is taken as incompressible, E* = 4/3 E). 0 = a rigid pad: only the geometric
  /// patch of the contact points twists. The default is a soft silicone skin.
  double pad_modulus_Pa = 1e6;
  /// Contact stiffness of the pads; 0 = rigid contacts. With a value, Bullet's soft-contact
  /// ERP/CFM model gives the pad this normal stiffness.
  double pad_stiffness_N_per_m = 0.0;
  double pad_damping_N_s_per_m = 0.0;
  /// Shear compliance of the pads: 0 = the pad is rigid on its finger; otherwise the pad
  /// (mass `pad_mass_kg`) hangs on the finger through springs of this stiffness along both
  /// tangent axes, so load reaches the wrist gradually as the hand lifts (a fingertip's skin).
  double pad_shear_stiffness_N_per_m = 0.0;
  double pad_shear_damping_N_s_per_m = 2.0;
  double pad_mass_kg = 0.005;
  double closing_speed_m_s = 0.01;     ///< finger speed while closing onto the object
  /// Force limit of the position-controlled finger motor while opening or closing [N].
  double finger_motor_force_N = 20.0;
  double max_grip_N = 40.0;            ///< actuator saturation

  /// Every bad field, as "hand.<key> = <value>: <expected>"; empty when valid.
  [[nodiscard]] std::vector<std::string> validate() const;
};

}  // namespace griplab::engine
