#pragma once
// The one field list of every typed setting a trial reads from an experiment (STYLE habit 3).
// `visit_trial_fields` names each field once by its dotted key; the same list drives parsing
// (ConfigReader), `--set` key checking and close-match suggestions, `griplab list keys`, and
// echoing. Policy and force-controller parameters have their own tables in policies/.

#include "engine/field_check.h"
#include "engine/grasp/hand_pregrasp.h"
#include "engine/pinch_scene.h"
#include "experiments/pinch_trial.h"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace griplab::experiments {

/// Settings beyond the engine's, mapped onto the running policy's parameters:
/// `grip.coulomb_factor` > 0 sets an open-loop grip of factor * m g / (2 mu) from the trial's
/// (possibly randomized) mass and mu; `grip.initial_N` >= 0 sets the initial grip of any
/// policy (open_loop: its constant grip), so one random draw serves policies compared side
/// by side.
/// What `griplab list keys` says about a key: its unit ("1" when dimensionless, "" for text
/// and choices), its valid values as `validate()` checks them, and one line of meaning.
struct KeyDoc {
  const char* unit;
  const char* range;
  const char* meaning;
};

struct GripSettings {
  double coulomb_factor = 0.0;
  double initial_N = -1.0;

  /// Every bad field, as "grip.<key> = <value>: <expected>"; empty when valid.
  [[nodiscard]] std::vector<std::string> validate() const {
    engine::FieldCheck c("grip");
    c.non_negative("coulomb_factor", coulomb_factor);
    c.require(initial_N == -1.0 || initial_N >= 0.0, "initial_N", initial_N,
              "must be -1 (the policy's own) or >= 0");
    return std::move(c).problems();
  }
};

struct TrialSettings {
  engine::SceneSpec scene;
  TrialProtocol protocol;
  SensorSuite sensors;
  GripSettings grip;
  std::string object_card;   ///< name of the object card the object came from, if any
  std::string hand_card;     ///< name of the hand card, if any
  /// Articulated hands: object cards placed around the target (engine/scene_placement.h),
  /// comma-separated, and their placement.
  std::string other_objects;
  double placement_margin_m = 0.01;
  double keep_out_radius_m = 0.12;
  std::vector<double> palm_pose;  ///< articulated hands: the pre-grasp's palm pose override
  engine::GraspCentre grasp_centre = engine::GraspCentre::centre_of_mass;
  engine::GraspSource grasp_source = engine::GraspSource::bounding_box;
  engine::GraspPredictionSettings prediction;  ///< grasp.source = prediction or oracle
  std::string grasp_synergy = "pinch";  ///< articulated hands: a [[hand.synergies]] name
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
  v("world.time_step_s", w.time_step_s, {"s", "(0, 0.01]", "fixed simulation step"});
  v("world.gravity_z_m_s2", w.gravity_z_m_s2, {"m/s^2", "< 0", "gravity along world z (z is up)"});
  v("world.solver_iterations", w.solver_iterations, {"1", ">= 1", "sequential-impulse solver iterations per step"});
  v("world.split_impulse", w.split_impulse, {"", "true | false", "keep position correction out of the contact impulses the sensors read"});
  v("world.split_impulse_erp", w.split_impulse_erp, {"1", "(0, 1]", "position-correction factor of the split-impulse pass"});
  v("world.contact_margin_m", w.contact_margin_m, {"m", "(0, 0.01)", "collision margin of every convex shape"});
  v("world.contact_breaking_threshold_m", w.contact_breaking_threshold_m, {"m", "> 0", "distance under which a pair keeps a contact point"});
  v.choice("world.friction_model", w.friction_model, {"", "", "Coulomb cone with pad patches, or Bullet's per-direction box"},
           {std::pair{"box", FrictionModel::box}, std::pair{"cone", FrictionModel::cone}});
  v("world.max_speed_m_s", w.max_speed_m_s, {"m/s", "> 0", "a body faster than this is an explosion: the trial is invalid"});
  v("world.sliding_speed_m_s", w.sliding_speed_m_s, {"m/s", "> 0", "a contact sliding faster than this uses the kinetic coefficient"});

  engine::HandSpec& h = t.scene.hand;
  v("hand.card", t.hand_card, {"", "a card in assets/hands", "hand card: pinch_gripper (the parallel jaw of the hand.* keys) or an articulated hand (leap_hand)"});
  v("hand.palm_mass_kg", h.palm_mass_kg, {"kg", "> 0", "mass of the gripper's palm"});
  v("hand.finger_mass_kg", h.finger_mass_kg, {"kg", "> 0", "mass of each finger"});
  v("hand.finger_length_m", h.finger_length_m, {"m", "> 0", "palm underside to pad centre"});
  v("hand.max_opening_m", h.max_opening_m, {"m", "> 0", "largest gap between the pad surfaces"});
  v("hand.pad_width_m", h.pad_width_m, {"m", "> 0", "pad extent along the hand's y"});
  v("hand.pad_height_m", h.pad_height_m, {"m", "> 0", "pad extent along the hand's z"});
  v("hand.pad_thickness_m", h.pad_thickness_m, {"m", "> 0", "pad thickness along the closing axis"});
  v("hand.taxels_y", h.taxels_y, {"1", "[1, 32]", "taxel columns across the pad width"});
  v("hand.taxels_z", h.taxels_z, {"1", "[1, 32]", "taxel rows across the pad height"});
  v("hand.pad_modulus_Pa", h.pad_modulus_Pa, {"Pa", "0 or [1e4, 1e11]", "Young's modulus of the pad elastomer (Hertz twist arm); 0 = rigid pad"});
  v("hand.pad_stiffness_N_per_m", h.pad_stiffness_N_per_m, {"N/m", ">= 0", "normal contact stiffness of the pads; 0 = rigid contacts"});
  v("hand.pad_damping_N_s_per_m", h.pad_damping_N_s_per_m, {"N s/m", ">= 0", "normal contact damping of the pads"});
  v("hand.pad_shear_stiffness_N_per_m", h.pad_shear_stiffness_N_per_m, {"N/m", ">= 0", "tangential spring between pad and finger; 0 = pad rigid on its finger"});
  v("hand.pad_shear_damping_N_s_per_m", h.pad_shear_damping_N_s_per_m, {"N s/m", ">= 0", "tangential damping between pad and finger"});
  v("hand.pad_mass_kg", h.pad_mass_kg, {"kg", "> 0", "mass of each pad (used when the pads hang on shear springs)"});
  v("hand.closing_speed_m_s", h.closing_speed_m_s, {"m/s", "> 0", "finger speed while closing onto the object"});
  v("hand.finger_motor_force_N", h.finger_motor_force_N, {"N", "> 0", "force limit of the finger motor while opening or closing"});
  v("hand.max_grip_N", h.max_grip_N, {"N", "> 0", "actuator saturation of the grip"});

  engine::ObjectSpec& o = t.scene.object;
  v("object.card", t.object_card, {"", "a card in assets/objects", "object card that fills the object.* keys a file leaves open"});
  v("object.name", o.name, {"", "text", "name in reports (default: the card's or mesh file's name)"});
  v.choice("object.shape", o.shape, {"", "", "primitive shape or a mesh file"},
           {std::pair{"box", ShapeKind::box}, std::pair{"sphere", ShapeKind::sphere},
            std::pair{"cylinder", ShapeKind::cylinder}, std::pair{"mesh", ShapeKind::mesh}});
  v("object.size_m", o.size_m, {"m", "each > 0", "box: full extents [x, y, z]; sphere: [radius]; cylinder: [radius, -, height]"});
  v("object.mesh", o.mesh_file, {"", "a mesh file (relative to the experiment file's folder)", "mesh file for shape = \"mesh\" (obj, stl, ply, ...)"});
  v("object.scale", o.mesh_scale_to_m, {"m per mesh unit", "> 0", "scale from mesh units to metres (0.001 for millimetre meshes)"});
  v.choice("object.collision", o.mesh_collision, {"", "", "one convex hull or a convex decomposition of the mesh"},
           {std::pair{"convex_hull", MeshCollision::convex_hull},
            std::pair{"decomposition", MeshCollision::decomposition}});
  v("object.hull_max_vertices", o.hull_max_vertices, {"1", ">= 4", "vertex budget of each convex hull"});
  v("object.mass_kg", o.mass_kg, {"kg", "> 0", "object mass"});
  v("object.com_offset_m", o.com_offset_m, {"m", "finite", "centre of mass relative to the uniform-density centroid, shape frame"});
  v("object.com_offset_x_fraction", o.com_offset_fraction[0], {"1", "[-0.5, 0.5]", "further centre-of-mass offset along shape x, a fraction of the shape's half-extent"});
  v("object.com_offset_y_fraction", o.com_offset_fraction[1], {"1", "[-0.5, 0.5]", "the same along shape y"});
  v("object.com_offset_z_fraction", o.com_offset_fraction[2], {"1", "[-0.5, 0.5]", "the same along shape z"});
  v("object.mu", o.mu, {"1", "(0, 5]", "finger-object static friction coefficient (exact, per pair)"});
  v("object.mu_table", o.mu_table, {"1", "[0, 5]", "object-table friction coefficient (exact, per pair)"});
  v("object.mu_kinetic", o.mu_kinetic, {"1", "-1 or (0, mu]", "kinetic finger-object coefficient while sliding; -1 = mu"});
  v("object.restitution", o.restitution, {"1", "[0, 1]", "coefficient of restitution"});
  v("object.rolling_friction_m", o.rolling_friction_m, {"m", "[0, 0.01]; > 0 with hand.pad_modulus_Pa > 0", "rolling resistance length (largest rolling torque = N x this)"});
  v("object.contact_radius_m", o.contact_radius_m, {"m", "0 or [1e-4, 10]", "object curvature radius at the pads, for the Hertz twist arm; 0 = half width"});
  v.choice("object.damage", o.damage, {"", "", "damage criterion"},
           {std::pair{"none", DamageKind::none}, std::pair{"normal_force", DamageKind::normal_force}});
  v("object.damage_threshold_N", o.damage_threshold_N, {"N", ">= 0 (> 0 with damage = normal_force)", "windowed pad normal force above which the object is damaged"});
  v("object.damage_window_s", o.damage_window_s, {"s", "> 0", "averaging window of the damage criterion"});
  v("object.slip_tolerance_m", o.slip_tolerance_m, {"m", "> 0", "largest slide relative to the hand after lift start that still counts as held"});
  v.choice("object.grasp_at", o.grasp_at, {"", "", "height of the grasp axis when scene.grasp_height_m is not set"},
           {std::pair{"centre_of_mass", engine::GraspHeight::centre_of_mass},
            std::pair{"widest", engine::GraspHeight::widest}});

  v("scene.object_yaw_rad", t.scene.object_yaw_rad, {"rad", "finite", "initial rotation of the object about world z"});
  v("scene.grasp_height_m", t.scene.grasp_height_m, {"m", "-1 or > 0", "height of the grasp axis above the table; -1 = from object.grasp_at"});
  v("scene.palm_pose", t.palm_pose, {"m, rad", "6 numbers, or [] for the automatic pre-grasp", "articulated hands: palm frame [x, y, z] from the target's centre of mass (world axes) and [roll, pitch, yaw] in the world"});
  v.choice("scene.grasp_centre", t.grasp_centre, {"", "", "articulated hands: the automatic grasp over the centre of mass or the bounding box's centre"},
           {std::pair{"centre_of_mass", engine::GraspCentre::centre_of_mass},
            std::pair{"bounds", engine::GraspCentre::bounds}});
  v.choice("grasp.source", t.grasp_source, {"", "", "articulated hands: where the pre-grasp comes from (bounding box, scene.palm_pose, camera prediction, full-knowledge oracle)"},
           {std::pair{"bounding_box", engine::GraspSource::bounding_box}, std::pair{"card", engine::GraspSource::card},
            std::pair{"prediction", engine::GraspSource::prediction}, std::pair{"oracle", engine::GraspSource::oracle}});
  v("grasp.synergy", t.grasp_synergy, {"", "a [[hand.synergies]] name of the hand card", "articulated hands: the grasp type (size -> posture map) of a grasp-size policy (tactile_synergy)"});
  engine::GraspSearchSettings& g = t.prediction.search;
  v("grasp.margin_m", g.margin_m, {"m", "[0, 0.05]", "least clearance of the pre-grasp hand from table and object (FCL)"});
  v("grasp.directions", g.directions, {"1", "[2, 360]", "grasp-axis directions over a full turn"});
  v("grasp.tilts_rad", g.tilts_rad, {"rad", "1-16 angles within +-1.2", "hand turns about the grasp axis from palm-down (approach directions)"});
  v("grasp.lifts_m", g.lifts_m, {"m", "1-16 heights within +-0.2", "grasp centre heights above the estimated centre of mass (stand-offs)"});
  v("grasp.com_weight", g.com_weight, {"1", "[0, 100]", "score penalty on the grasp axis's distance from the estimated centre of mass, per opening"});
  v("grasp.tilt_weight", g.tilt_weight, {"1", "[0, 100]", "score penalty per 0.35 rad of tilt"});
  engine::CameraView& cam = t.prediction.camera;
  v("camera.distance_m", cam.distance_m, {"m", "[0.5, 3.86]", "grasp prediction: camera distance from its aim point"});
  v("camera.elevation_rad", cam.elevation_rad, {"rad", "[0.1, pi/2]", "grasp prediction: camera height angle above the table"});
  v("camera.azimuth_rad", cam.azimuth_rad, {"rad", "within +-4 pi", "grasp prediction: camera direction about world z from +x"});
  v("camera.aim_x_m", cam.aim_W.x(), {"m", "within +-1", "grasp prediction: aim point on the table, world x (the target rests at 0)"});
  v("camera.aim_y_m", cam.aim_W.y(), {"m", "within +-1", "grasp prediction: aim point on the table, world y"});
  v("camera.noise", cam.noise, {"", "true or false", "grasp prediction: the depth noise model (camera/depth_noise.h)"});
  v("scene.other_objects", t.other_objects, {"", "object card names, comma-separated", "articulated hands: other objects placed on the table around the target; \"\" = none"});
  v("scene.placement_margin_m", t.placement_margin_m, {"m", ">= 0", "least surface distance (FCL) between the placed objects"});
  v("scene.keep_out_radius_m", t.keep_out_radius_m, {"m", ">= 0", "no other object within this horizontal distance of the target's axis (room for the hand)"});
  v("scene.hand_clearance_m", t.scene.hand_clearance_m, {"m", ">= 0", "initial gap between each pad and the object's bounds"});

  TrialProtocol& p = t.protocol;
  v("protocol.settle_s", p.settle_s, {"s", ">= 0", "hand open, the object settles on the table"});
  v("protocol.close_timeout_s", p.close_timeout_s, {"s", "> 0", "longest the fingers may take to reach the object"});
  v("protocol.contact_threshold_N", p.contact_threshold_N, {"N", "> 0", "ideal pad normal force that counts as touching"});
  v("protocol.squeeze_s", p.squeeze_s, {"s", ">= 0", "fingers push with the initial grip while the object still rests"});
  v("protocol.lift_height_m", p.lift_height_m, {"m", ">= 0", "height the wrist rises on a cosine profile"});
  v("protocol.lift_s", p.lift_s, {"s", "> 0", "duration of the lift"});
  v("protocol.hold_s", p.hold_s, {"s", ">= 0", "duration of the hold after the lift (slip is judged here)"});
  v("protocol.arm_waypoints", p.arm_waypoints, {"s, m, rad", "7 numbers per waypoint, t_s increasing", "transport after the lift: [t_s, x, y, z, roll, pitch, yaw] per waypoint, from the lifted pose (world axes)"});
  v("protocol.squeeze_rate_per_s", p.squeeze_rate_per_s, {"1/s", "(0, 100]", "articulated hands: rate of each finger's squeeze step along delta_q_grasp until contact"});
  v("protocol.squeeze_extra", p.squeeze_extra, {"1", "[0, 2]", "articulated hands: pre-computed squeeze depth past first contact, in delta_q_grasp steps"});
  v("protocol.push_N", p.push.force_N, {"N", "[0, 1000]", "articulated hands: size of a push on the object after the lift; 0 = none"});
  v("protocol.push_start_s", p.push.start_s, {"s", ">= 0", "start of the push, from the end of the lift"});
  v("protocol.push_duration_s", p.push.duration_s, {"s", "> 0", "duration of the push (it must end within transport + hold)"});
  v("protocol.push_azimuth_rad", p.push.azimuth_rad, {"rad", "within +-4 pi", "push direction about world z, from +x"});
  v("protocol.push_elevation_rad", p.push.elevation_rad, {"rad", "within +-pi/2", "push direction up from the horizontal"});
  v("protocol.place_s", p.place_s, {"s", "[0, 600]", "articulated hands: after the hold, lower the hand until the policy releases, at most this long; 0 = no place phase"});
  v("protocol.place_speed_m_s", p.place_speed_m_s, {"m/s", "(0, 1]", "lowering speed of the place phase"});
  v("protocol.release_s", p.release_s, {"s", "[0, 600]", "the hand letting go after the place phase, the arm still"});
  ObjectReceiver& rx = p.receiver;
  v("protocol.receiver_weights", rx.weights, {"1", "[0, 100]", "articulated hands: a receiver's pull after the lift, in object weights; 0 = none"});
  v("protocol.receiver_up", rx.up, {"1", "[-1, 1]", "world z component of the pull's direction (uniform draws: uniform on the sphere)"});
  v("protocol.receiver_azimuth_rad", rx.azimuth_rad, {"rad", "within +-4 pi", "pull direction about world z, from +x"});
  v("protocol.receiver_start_s", rx.start_s, {"s", ">= 0", "start of the pull, from the end of the lift"});
  v("protocol.receiver_ramp_s", rx.ramp_s, {"s", "> 0", "rise time of the pull"});
  v("protocol.receiver_stiffness_N_per_m", rx.stiffness_N_per_m, {"N/m", "[1, 1e5]", "the receiver's spring"});
  v("protocol.receiver_damping_N_s_per_m", rx.damping_N_s_per_m, {"N s/m", "[0, 1000]", "the receiver's damper"});
  v("protocol.pour_mass_kg", p.pour_mass_kg, {"kg", ">= 0", "mass poured into the object during the hold; 0 = none"});
  v("protocol.pour_start_s", p.pour_start_s, {"s", ">= 0", "start of the pour, from the start of the hold"});
  v("protocol.pour_s", p.pour_s, {"s", "> 0", "duration of the pour"});
  v("protocol.pour_rate_variation", p.pour_rate_variation, {"1", "[0, 1)", "relative random variation of the pour rate per segment"});
  v("protocol.pour_segments", p.pour_segments, {"1", "[1, 1000]", "equal time slices of the pour, each with its own rate"});
  v("protocol.trace_rate_Hz", p.trace_rate_Hz, {"Hz", "(0, 1e6]", "sample rate of `griplab trace` time series"});
  v("protocol.max_sim_s", p.max_sim_s, {"s", "(0, 1e6]", "bound on one trial's simulated time; longer protocols are refused"});
  v("protocol.max_steps", p.max_steps, {"1", "[1, 1e12]", "bound on one trial's steps; more are refused"});

  const auto sensor = [&](const std::string& prefix, const char* unit, engine::SensorSpec& s) {
    v(prefix + ".rate_Hz", s.rate_Hz, {"Hz", "(0, 1e5]", "sample rate of the channel"});
    v(prefix + ".range_min", s.range_min, {unit, "< range_max", "smallest reportable value"});
    v(prefix + ".range_max", s.range_max, {unit, "> range_min", "largest reportable value"});
    v(prefix + ".resolution", s.resolution, {unit, ">= 0", "quantization step; 0 = continuous"});
    v(prefix + ".noise_std", s.noise_std, {unit, ">= 0", "standard deviation of additive Gaussian noise"});
  };
  sensor("sensors.wrist", "N", t.sensors.wrist_force);
  sensor("sensors.wrist_torque", "N m", t.sensors.wrist_torque);
  sensor("sensors.tactile", "N", t.sensors.tactile);

  v("grip.coulomb_factor", t.grip.coulomb_factor, {"1", ">= 0", "> 0: open-loop grip of factor x m g / (2 mu) from the trial's mass and mu"});
  v("grip.initial_N", t.grip.initial_N, {"N", "-1 or >= 0", "initial grip of any policy (open_loop: its constant grip); -1 = the policy's own"});
  v("policy.name", t.policy, {"", "see `griplab list policies`", "grip policy that runs the trial"});
  v("force_controller.name", t.force_controller, {"", "see `griplab list policies`", "force loop between the policy and the finger actuators"});
}

}  // namespace griplab::experiments
