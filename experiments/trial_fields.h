#pragma once
// The one field list of every typed setting a trial reads from an experiment (STYLE habit 3).
// `visit_trial_fields` names each field once by its dotted key; the same list drives parsing
// (ConfigReader), `--set` key checking and close-match suggestions, `griplab list keys`, and
// echoing. Policy and force-controller parameters have their own tables in policies/.

#include "engine/pinch_scene.h"
#include "experiments/pinch_trial.h"

#include <Eigen/Core>

#include <string>
#include <utility>

namespace griplab::experiments {

/// Settings beyond the engine's, mapped onto the running policy's parameters:
/// `grip.coulomb_factor` > 0 sets an open-loop grip of factor * m g / (2 mu) from the trial's
/// (possibly randomized) mass and mu; `grip.initial_N` >= 0 sets the initial grip of any
/// policy (open_loop: its constant grip), so one random draw serves policies compared side
/// by side.
struct GripSettings {
  double coulomb_factor = 0.0;
  double initial_N = -1.0;
};

struct TrialSettings {
  engine::SceneSpec scene;
  TrialProtocol protocol;
  SensorSuite sensors;
  GripSettings grip;
  std::string object_card;   ///< name of the object card the object came from, if any
  std::string policy = "open_loop";
  std::string force_controller = "ideal";
};

template <class V>
void visit_trial_fields(V& v, TrialSettings& t) {
  using engine::DamageKind;
  using engine::FrictionModel;
  using engine::MeshCollision;
  using engine::ShapeKind;
  engine::WorldSettings& w = t.scene.world;
  v("world.time_step_s", w.time_step_s);
  v("world.gravity_z_m_s2", w.gravity_z_m_s2);
  v("world.solver_iterations", w.solver_iterations);
  v("world.split_impulse", w.split_impulse);
  v("world.split_impulse_erp", w.split_impulse_erp);
  v("world.contact_margin_m", w.contact_margin_m);
  v("world.contact_breaking_threshold_m", w.contact_breaking_threshold_m);
  v.choice("world.friction_model", w.friction_model,
           {std::pair{"box", FrictionModel::box}, std::pair{"cone", FrictionModel::cone}});
  v("world.max_speed_m_s", w.max_speed_m_s);
  v("world.sliding_speed_m_s", w.sliding_speed_m_s);

  engine::HandSpec& h = t.scene.hand;
  v("hand.palm_mass_kg", h.palm_mass_kg);
  v("hand.finger_mass_kg", h.finger_mass_kg);
  v("hand.finger_length_m", h.finger_length_m);
  v("hand.max_opening_m", h.max_opening_m);
  v("hand.pad_width_m", h.pad_width_m);
  v("hand.pad_height_m", h.pad_height_m);
  v("hand.pad_thickness_m", h.pad_thickness_m);
  v("hand.taxels_y", h.taxels_y);
  v("hand.taxels_z", h.taxels_z);
  v("hand.pad_modulus_Pa", h.pad_modulus_Pa);
  v("hand.pad_stiffness_N_per_m", h.pad_stiffness_N_per_m);
  v("hand.pad_damping_N_s_per_m", h.pad_damping_N_s_per_m);
  v("hand.pad_shear_stiffness_N_per_m", h.pad_shear_stiffness_N_per_m);
  v("hand.pad_shear_damping_N_s_per_m", h.pad_shear_damping_N_s_per_m);
  v("hand.pad_mass_kg", h.pad_mass_kg);
  v("hand.closing_speed_m_s", h.closing_speed_m_s);
  v("hand.finger_motor_force_N", h.finger_motor_force_N);
  v("hand.max_grip_N", h.max_grip_N);

  engine::ObjectSpec& o = t.scene.object;
  v("object.card", t.object_card);
  v("object.name", o.name);
  v.choice("object.shape", o.shape,
           {std::pair{"box", ShapeKind::box}, std::pair{"sphere", ShapeKind::sphere},
            std::pair{"cylinder", ShapeKind::cylinder}, std::pair{"mesh", ShapeKind::mesh}});
  v("object.size_m", o.size_m);
  v("object.mesh", o.mesh_file);
  v("object.scale", o.mesh_scale_to_m);
  v.choice("object.collision", o.mesh_collision,
           {std::pair{"convex_hull", MeshCollision::convex_hull},
            std::pair{"decomposition", MeshCollision::decomposition}});
  v("object.hull_max_vertices", o.hull_max_vertices);
  v("object.mass_kg", o.mass_kg);
  v("object.com_offset_m", o.com_offset_m);
  v("object.mu", o.mu);
  v("object.mu_table", o.mu_table);
  v("object.mu_kinetic", o.mu_kinetic);
  v("object.restitution", o.restitution);
  v("object.rolling_friction_m", o.rolling_friction_m);
  v("object.contact_radius_m", o.contact_radius_m);
  v.choice("object.damage", o.damage,
           {std::pair{"none", DamageKind::none}, std::pair{"normal_force", DamageKind::normal_force}});
  v("object.damage_threshold_N", o.damage_threshold_N);
  v("object.damage_window_s", o.damage_window_s);
  v("object.slip_tolerance_m", o.slip_tolerance_m);
  v.choice("object.grasp_at", o.grasp_at,
           {std::pair{"centre_of_mass", engine::GraspHeight::centre_of_mass},
            std::pair{"widest", engine::GraspHeight::widest}});

  v("scene.object_yaw_rad", t.scene.object_yaw_rad);
  v("scene.grasp_height_m", t.scene.grasp_height_m);
  v("scene.hand_clearance_m", t.scene.hand_clearance_m);

  TrialProtocol& p = t.protocol;
  v("protocol.settle_s", p.settle_s);
  v("protocol.close_timeout_s", p.close_timeout_s);
  v("protocol.contact_threshold_N", p.contact_threshold_N);
  v("protocol.squeeze_s", p.squeeze_s);
  v("protocol.lift_height_m", p.lift_height_m);
  v("protocol.lift_s", p.lift_s);
  v("protocol.hold_s", p.hold_s);
  v("protocol.pour_mass_kg", p.pour_mass_kg);
  v("protocol.pour_start_s", p.pour_start_s);
  v("protocol.pour_s", p.pour_s);
  v("protocol.pour_rate_variation", p.pour_rate_variation);
  v("protocol.pour_segments", p.pour_segments);
  v("protocol.trace_rate_Hz", p.trace_rate_Hz);
  v("protocol.max_sim_s", p.max_sim_s);
  v("protocol.max_steps", p.max_steps);

  const auto sensor = [&](const std::string& prefix, engine::SensorSpec& s) {
    v(prefix + ".rate_Hz", s.rate_Hz);
    v(prefix + ".range_min", s.range_min);
    v(prefix + ".range_max", s.range_max);
    v(prefix + ".resolution", s.resolution);
    v(prefix + ".noise_std", s.noise_std);
  };
  sensor("sensors.wrist", t.sensors.wrist_force);
  sensor("sensors.wrist_torque", t.sensors.wrist_torque);
  sensor("sensors.tactile", t.sensors.tactile);

  v("grip.coulomb_factor", t.grip.coulomb_factor);
  v("grip.initial_N", t.grip.initial_N);
  v("policy.name", t.policy);
  v("force_controller.name", t.force_controller);
}

}  // namespace griplab::experiments
