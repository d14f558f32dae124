#include "engine/pinch_scene.h"

#include "engine/bullet_object_shape.h"
#include "engine/camera/shape_surface.h"
#include "engine/contact_dispatcher.h"
#include "engine/contact_solver.h"
#include "engine/field_check.h"
#include "engine/input_error.h"
#include "engine/resting_face.h"
#include "engine/table_placement.h"
#include "engine/wrist_load_cell.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace griplab::engine {
namespace {

btVector3 to_bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform to_bt(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.rotation();
  btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                    R(2, 2));
  return btTransform(basis, to_bt(Eigen::Vector3d(T.translation())));
}

Eigen::Isometry3d to_eigen(const btTransform& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& b = T.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = b[r][c];
  }
  out.translation() = to_eigen(T.getOrigin());
  return out;
}

// Collision groups: who touches whom.
constexpr int kGroupTable = 1 << 0;
constexpr int kGroupObject = 1 << 1;
constexpr int kGroupFinger = 1 << 2;
constexpr int kMaskNone = 0;

/// Rotation of pad frame P in hand frame H (contact_record.h): z_P = closing direction,
/// y_P = z_H, x_P = y_P x z_P.
Eigen::Matrix3d R_H_P(int pad) {
  const Eigen::Vector3d z_P(pad == 0 ? 1.0 : -1.0, 0.0, 0.0);
  const Eigen::Vector3d y_P = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d R;
  R.col(0) = y_P.cross(z_P);
  R.col(1) = y_P;
  R.col(2) = z_P;
  return R;
}

}  // namespace

std::vector<std::string> SceneSpec::validate() const {
  std::vector<std::string> problems = world.validate();
  for (auto& p : object.validate()) problems.push_back(p);
  for (auto& p : hand.validate()) problems.push_back(p);
  FieldCheck scene("scene");
  scene.require(std::isfinite(object_yaw_rad), "object_yaw_rad", object_yaw_rad, "must be finite");
  scene.require(grasp_height_m == -1.0 || grasp_height_m > 0.0, "grasp_height_m", grasp_height_m,
                "must be -1 (from object.grasp_at) or > 0");
  scene.non_negative("hand_clearance_m", hand_clearance_m);
  for (auto& p : std::move(scene).problems()) problems.push_back(p);
  if (pregrasp) {
    const bool level = pregrasp->T_W_H.matrix().allFinite() &&
                       (pregrasp->T_W_H.linear().col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-9;
    if (!level) problems.emplace_back("the predicted pinch pre-grasp is not a finite, level hand pose");
    if (!(pregrasp->opening_m > 0.0 && pregrasp->opening_m <= hand.max_opening_m)) {
      problems.emplace_back("the predicted pinch pre-grasp's opening is not within (0, hand.max_opening_m]");
    }
  }
  if (hand.pad_modulus_Pa > 0.0 && object.rolling_friction_m == 0.0) {
    // Bullet 3.24 creates a contact's twisting row only where its rolling coefficient is > 0.
    problems.push_back(
        "object.rolling_friction_m = 0 with hand.pad_modulus_Pa > 0: the pads' twisting "
        "friction needs a rolling coefficient > 0 (or set hand.pad_modulus_Pa = 0)");
  }
  return problems;
}

struct PinchScene::Impl {
  SceneSpec spec;
  ObjectGeometry geometry;
  double time_s = 0.0;
  double bullet_wall_s = 0.0;

  // Bullet world. Declaration order is destruction order reversed: bodies go first.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<ContactDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<ContactSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;
  BulletObjectShape object_shape;

  btRigidBody* table = nullptr;
  btRigidBody* object = nullptr;
  btRigidBody* arm = nullptr;    // kinematic: follows the hand target
  btRigidBody* palm = nullptr;
  btRigidBody* fingers[2] = {nullptr, nullptr};  // driven by the prismatic joints
  btRigidBody* pads[2] = {nullptr, nullptr};     // carry the taxels; == fingers when rigid
  btGeneric6DofSpring2Constraint* finger_joints[2] = {nullptr, nullptr};
  btFixedConstraint* wrist_joint = nullptr;
  btJointFeedback wrist_feedback;

  Eigen::Isometry3d T_palm_H = Eigen::Isometry3d::Identity();  // hand frame in palm frame
  Eigen::Isometry3d T_H_S = Eigen::Isometry3d::Identity();     // sensor frame in hand frame
  Eigen::Isometry3d T_F_P[2];                                  // pad frame in finger frame
  Eigen::Isometry3d initial_T_W_H = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d target_T_W_H = Eigen::Isometry3d::Identity();
  FingerCommand finger_command;
  Eigen::Vector3d pending_torque_W = Eigen::Vector3d::Zero();  ///< apply_object_torque
  double object_base_mass_kg = 0.0;
  double object_contact_radius_m = 0.0;  ///< for the pads' Hertzian twist arm
  Eigen::Vector3d object_base_inertia = Eigen::Vector3d::Ones();

  explicit Impl(const SceneSpec& s) : spec(s) {
    if (const auto problems = spec.validate(); !problems.empty()) {
      throw InputError(join_problems(problems));
    }
    build_world();
    build_table();
    build_object();
    build_hand();
  }

  btRigidBody* add_body(double mass, btCollisionShape* shape, const btTransform& T,
                        const btVector3& inertia, int group, int mask) {
    motion_states.push_back(std::make_unique<btDefaultMotionState>(T));
    btRigidBody::btRigidBodyConstructionInfo info(mass, motion_states.back().get(), shape,
                                                  inertia);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* body = bodies.back().get();
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setSleepingThresholds(spec.world.linear_sleep_threshold_m_s, 0.0);
    world->addRigidBody(body, group, mask);
    return body;
  }

  void build_world() {
    collision_config = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher = std::make_unique<ContactDispatcher>(collision_config.get(),
                                                     spec.world.contact_breaking_threshold_m);
    broadphase = std::make_unique<btDbvtBroadphase>();
    solver = std::make_unique<ContactSolver>(spec.world.friction_model,
                                             spec.world.sliding_speed_m_s);
    world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                      solver.get(), collision_config.get());
    world->setGravity(btVector3(0, 0, spec.world.gravity_z_m_s2));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = spec.world.solver_iterations;
    // SPEC §3.2: two friction directions, also at rest.
    info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_USE_WARMSTARTING;
    // Friction directions from the contact normal alone (btPlaneSpace1), not from the noisy
    // relative velocity: for a pad whose normal is the hand's x axis they are the hand's y and
    // z axes, so the box limit is exact for loads along gravity (README, "Contacts").
    info.m_solverMode |= SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION;
    // Rows in a shuffled order (the solver's own seeded generator: deterministic per trial).
    // In a fixed order the sweep's bias, carried from step to step by warm starting, winds up
    // a sideways couple between the two pads of a held object (README, "Contacts").
    info.m_solverMode |= SOLVER_RANDMIZE_ORDER;
    info.m_splitImpulse = spec.world.split_impulse ? 1 : 0;
    // Bullet only splits contacts deeper than this threshold (default -4 cm); at 0 every
    // penetrating contact is corrected by the split pass and not by the measured impulse.
    info.m_splitImpulsePenetrationThreshold = 0.0;
    info.m_erp2 = spec.world.split_impulse_erp;
    info.m_globalCfm = 0.0;
  }

  void build_table() {
    shapes.push_back(std::make_unique<btBoxShape>(btVector3(0.4, 0.4, 0.025)));
    shapes.back()->setMargin(spec.world.contact_margin_m);
    btTransform T = btTransform::getIdentity();
    T.setOrigin(btVector3(0, 0, -0.025));
    table = add_body(0.0, shapes.back().get(), T, btVector3(0, 0, 0), kGroupTable,
                     kGroupObject | kGroupFinger);
    table->setRestitution(1.0);
    // Friction is set per pair in the contact solver (build_object, build_finger; SPEC §3.3);
    // Bullet's per-body coefficients are not used.
    table->setFriction(0.0);
  }

  void build_object() {
    const ObjectSpec& o = spec.object;
    object_shape = build_object_shape(o, spec.world.contact_margin_m);
    geometry.volume_m3 = object_shape.volume_m3;
    geometry.collision_parts = static_cast<int>(object_shape.children.size());

    const TablePlacement placed = place_on_table(object_shape, spec.object_yaw_rad);
    const Eigen::Isometry3d& T_W_O = placed.T_W_O;
    const Eigen::Vector3d& lo = placed.lo_W;
    const Eigen::Vector3d& hi = placed.hi_W;
    geometry.half_extent_W = 0.5 * (hi - lo);
    const Eigen::Isometry3d& T_W_B = placed.T_W_B;

    object_base_mass_kg = o.mass_kg;
    object_base_inertia = object_shape.principal_inertia_kgm2;
    object = add_body(o.mass_kg, object_shape.compound.get(), to_bt(T_W_B),
                      to_bt(object_base_inertia), kGroupObject, kGroupTable | kGroupFinger);
    object->setFriction(0.0);
    object->setRestitution(o.restitution);
    // Kinetic friction while sliding; its ratio to mu also scales the table's coefficient.
    const double kinetic_ratio = o.mu_kinetic > 0.0 ? o.mu_kinetic / o.mu : 1.0;
    ContactPairMaterial on_table;
    on_table.mu = o.mu_table;
    on_table.mu_kinetic = o.mu_table * kinetic_ratio;
    on_table.rolling_m = o.rolling_friction_m;
    solver->set_pair(object, table, on_table);

    geometry.grasp_height_m = spec.grasp_height_m >= 0.0 ? spec.grasp_height_m
                              : o.grasp_at == GraspHeight::widest
                                  ? widest_height(T_W_O, T_W_B.translation().z())
                                  : T_W_B.translation().z();
    // Pads must not touch the table: the grasp axis sits at least half a pad above it.
    geometry.grasp_height_m =
        std::max(geometry.grasp_height_m, 0.5 * spec.hand.pad_height_m + 0.002);
    if (spec.pregrasp) {
      geometry.grasp_height_m = spec.pregrasp->T_W_H.translation().z();
      geometry.initial_opening_m = spec.pregrasp->opening_m;
      const double width = spec.pregrasp->opening_m - 2.0 * spec.hand_clearance_m;
      object_contact_radius_m = o.contact_radius_m > 0.0 ? o.contact_radius_m : 0.5 * std::max(width, 1e-3);
      return;
    }
    const double width_x = hi.x() - lo.x();
    object_contact_radius_m = o.contact_radius_m > 0.0 ? o.contact_radius_m : 0.5 * width_x;
    geometry.initial_opening_m =
        std::min(width_x + 2.0 * spec.hand_clearance_m, spec.hand.max_opening_m);
    if (width_x >= spec.hand.max_opening_m) {
      std::ostringstream os;
      os << "object '" << o.name << "': width " << width_x << " m along the closing axis "
         << "does not fit the hand's max_opening_m = " << spec.hand.max_opening_m;
      throw InputError(os.str());
    }
  }

  /// Height above the table where the object is widest along world x (the pinch axis), from
  /// its mesh vertices in 1 mm slices; the middle of the widest slices when several tie
  /// within 0.2 mm. `fallback` for primitives, which are widest at their centre.
  double widest_height(const Eigen::Isometry3d& T_W_O, double fallback) const {
    const auto& points = object_shape.surface_points_O;
    if (points.empty()) return fallback;
    constexpr double kSlice_m = 0.001;
    constexpr double kTie_m = 0.0002;
    std::vector<std::pair<double, double>> slices;  // (min x, max x) per slice
    for (const Eigen::Vector3d& p_O : points) {
      const Eigen::Vector3d p = T_W_O * p_O;
      const auto i = static_cast<std::size_t>(std::max(0.0, p.z()) / kSlice_m);
      if (i >= slices.size()) slices.resize(i + 1, {1e9, -1e9});
      slices[i].first = std::min(slices[i].first, p.x());
      slices[i].second = std::max(slices[i].second, p.x());
    }
    double widest = 0.0;
    for (const auto& [lo, hi] : slices) widest = std::max(widest, hi - lo);
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < slices.size(); ++i) {
      if (slices[i].second - slices[i].first >= widest - kTie_m) {
        sum += (static_cast<double>(i) + 0.5) * kSlice_m;
        ++count;
      }
    }
    return sum / count;
  }

  void build_hand() {
    const HandSpec& h = spec.hand;
    const double palm_half_z = 0.01;
    initial_T_W_H = Eigen::Isometry3d::Identity();
    initial_T_W_H.translation() = Eigen::Vector3d(0, 0, geometry.grasp_height_m);
    if (spec.pregrasp) initial_T_W_H = spec.pregrasp->T_W_H;
    target_T_W_H = initial_T_W_H;
    T_palm_H.translation() = Eigen::Vector3d(0, 0, -(h.finger_length_m + palm_half_z));
    T_H_S.translation() = Eigen::Vector3d(0, 0, h.finger_length_m + 2.0 * palm_half_z);
    const Eigen::Isometry3d T_W_palm = initial_T_W_H * T_palm_H.inverse();

    // Arm: a kinematic body at the sensor frame that collides with nothing.
    shapes.push_back(std::make_unique<btSphereShape>(0.01));
    arm = add_body(0.0, shapes.back().get(), to_bt(initial_T_W_H * T_H_S), btVector3(0, 0, 0),
                   kGroupFinger, kMaskNone);
    arm->setCollisionFlags(arm->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT |
                           btCollisionObject::CF_NO_CONTACT_RESPONSE);

    // Palm: collision-free (its only role is to carry the fingers and the load cell).
    const btVector3 palm_half(0.04, 0.03, palm_half_z);
    shapes.push_back(std::make_unique<btBoxShape>(palm_half));
    btVector3 palm_inertia;
    shapes.back()->calculateLocalInertia(h.palm_mass_kg, palm_inertia);
    palm = add_body(h.palm_mass_kg, shapes.back().get(), to_bt(T_W_palm), palm_inertia,
                    kGroupFinger, kMaskNone);

    // Wrist: palm (A) rigidly fixed to the arm (B); the joint feedback is the load cell.
    const btTransform frame_palm = to_bt(T_palm_H * T_H_S);
    wrist_joint = new btFixedConstraint(*palm, *arm, frame_palm, btTransform::getIdentity());
    constraints.emplace_back(wrist_joint);
    // btVector3 leaves its storage as it finds it, and Bullet writes the feedback only when it
    // solves the joint: zero until then (the settle phase's first samples read it).
    for (btVector3* v : {&wrist_feedback.m_appliedForceBodyA, &wrist_feedback.m_appliedTorqueBodyA,
                         &wrist_feedback.m_appliedForceBodyB, &wrist_feedback.m_appliedTorqueBodyB}) {
      v->setZero();
    }
    wrist_joint->setJointFeedback(&wrist_feedback);
    wrist_joint->enableFeedback(true);
    world->addConstraint(wrist_joint, /*disableCollisionsBetweenLinkedBodies=*/true);

    for (int pad = 0; pad < 2; ++pad) build_finger(pad, T_W_palm);
  }

  void build_finger(int pad, const Eigen::Isometry3d& T_W_palm) {
    const HandSpec& h = spec.hand;
    // Finger frame F: pad frame orientation, origin at the pad box centre. One convex box per
    // pad: the taxel grid is a sensor model over its contact points (pad_contacts).
    shapes.push_back(std::make_unique<btBoxShape>(
        btVector3(0.5 * h.pad_width_m, 0.5 * h.pad_height_m, 0.5 * h.pad_thickness_m)));
    auto* pad_box = static_cast<btBoxShape*>(shapes.back().get());
    pad_box->setMargin(spec.world.contact_margin_m);
    // Face features, so a flat face on the pad gets a clipped contact polygon (up to four
    // points) instead of one point per step.
    pad_box->initializePolyhedralFeatures();
    btCollisionShape* pad_shape = pad_box;
    T_F_P[pad] = Eigen::Isometry3d::Identity();
    T_F_P[pad].translation() = Eigen::Vector3d(0, 0, 0.5 * h.pad_thickness_m);

    const Eigen::Matrix3d R = R_H_P(pad);
    Eigen::Isometry3d T_H_F = Eigen::Isometry3d::Identity();
    T_H_F.linear() = R;
    // Pad surface at -opening/2 along the closing direction; box centre half a pad behind it.
    T_H_F.translation() = -(0.5 * geometry.initial_opening_m + 0.5 * h.pad_thickness_m) * R.col(2);
    const Eigen::Isometry3d T_W_F = initial_T_W_H * T_H_F;

    const bool compliant = h.pad_shear_stiffness_N_per_m > 0.0;
    const double pad_mass = compliant ? h.pad_mass_kg : h.finger_mass_kg;
    btVector3 inertia;
    pad_shape->calculateLocalInertia(pad_mass, inertia);
    btRigidBody* pad_body = add_body(pad_mass, pad_shape, to_bt(T_W_F), inertia, kGroupFinger,
                                     kGroupObject | kGroupTable);
    pad_body->setFriction(0.0);
    ContactPairMaterial on_pad;
    on_pad.mu = spec.object.mu;
    on_pad.mu_kinetic = spec.object.mu_kinetic > 0.0 ? spec.object.mu_kinetic : spec.object.mu;
    on_pad.rolling_m = spec.object.rolling_friction_m;
    on_pad.patch = true;
    on_pad.curvature_radius_m = object_contact_radius_m;
    // An incompressible elastomer (Poisson ratio 1/2) on a rigid object: E* = E / (1 - 1/4).
    on_pad.modulus_eff_Pa = 4.0 / 3.0 * h.pad_modulus_Pa;
    solver->set_pair(pad_body, object, on_pad);
    pad_body->setRestitution(0.0);
    if (h.pad_stiffness_N_per_m > 0.0) {
      pad_body->setContactStiffnessAndDamping(h.pad_stiffness_N_per_m, h.pad_damping_N_s_per_m);
    }
    pads[pad] = pad_body;
    btRigidBody* finger = pad_body;
    if (compliant) {
      // A shear-compliant pad: the taxel body hangs on the finger through springs along the
      // pad's two tangent axes (x_P, y_P); the normal axis and all rotations are locked.
      shapes.push_back(std::make_unique<btBoxShape>(
          btVector3(0.5 * h.pad_width_m, 0.5 * h.pad_height_m, 0.5 * h.pad_thickness_m)));
      btVector3 link_inertia;
      shapes.back()->calculateLocalInertia(h.finger_mass_kg, link_inertia);
      finger = add_body(h.finger_mass_kg, shapes.back().get(), to_bt(T_W_F), link_inertia,
                        kGroupFinger, kMaskNone);
      auto* shear = new btGeneric6DofSpring2Constraint(*finger, *pad_body, btTransform::getIdentity(),
                                                       btTransform::getIdentity(), RO_XYZ);
      constraints.emplace_back(shear);
      shear->setLinearLowerLimit(btVector3(1, 1, 0));  // lower > upper: free axis
      shear->setLinearUpperLimit(btVector3(-1, -1, 0));
      shear->setAngularLowerLimit(btVector3(0, 0, 0));
      shear->setAngularUpperLimit(btVector3(0, 0, 0));
      for (int axis = 0; axis < 2; ++axis) {
        shear->enableSpring(axis, true);
        shear->setStiffness(axis, h.pad_shear_stiffness_N_per_m, /*limitIfNeeded=*/false);
        shear->setDamping(axis, h.pad_shear_damping_N_s_per_m, /*limitIfNeeded=*/false);
        shear->setEquilibriumPoint(axis, 0.0);
      }
      world->addConstraint(shear, /*disableCollisionsBetweenLinkedBodies=*/true);
    }
    fingers[pad] = finger;

    // Prismatic joint: frame A in the palm at H with x along the closing direction; frame B
    // at the finger origin with the same axes. Joint position = finger origin along the
    // closing direction relative to H (negative: the pad is behind the centre line).
    Eigen::Isometry3d T_H_J = Eigen::Isometry3d::Identity();
    T_H_J.linear().col(0) = R.col(2);
    T_H_J.linear().col(1) = Eigen::Vector3d::UnitZ().cross(R.col(2));
    T_H_J.linear().col(2) = Eigen::Vector3d::UnitZ();
    const Eigen::Isometry3d T_palm_J = T_palm_H * T_H_J;
    Eigen::Isometry3d T_F_J = T_W_F.inverse() * T_W_palm * T_palm_J;
    T_F_J.translation().setZero();
    auto* joint = new btGeneric6DofSpring2Constraint(*palm, *finger, to_bt(T_palm_J),
                                                     to_bt(T_F_J), RO_XYZ);
    constraints.emplace_back(joint);
    const double open_limit = -(0.5 * h.max_opening_m + 0.5 * h.pad_thickness_m);
    const double closed_limit = -0.5 * h.pad_thickness_m;
    joint->setLinearLowerLimit(btVector3(open_limit, 0, 0));
    joint->setLinearUpperLimit(btVector3(closed_limit, 0, 0));
    joint->setAngularLowerLimit(btVector3(0, 0, 0));
    joint->setAngularUpperLimit(btVector3(0, 0, 0));
    joint->enableMotor(0, true);
    joint->setTargetVelocity(0, 0.0);
    joint->setMaxMotorForce(0, h.finger_motor_force_N);
    finger_joints[pad] = joint;
    world->addConstraint(joint, /*disableCollisionsBetweenLinkedBodies=*/true);
  }

  void apply_finger_command() {
    const HandSpec& h = spec.hand;
    // btGeneric6DofSpring2Constraint's motor drives the joint position towards decreasing
    // values for a positive target velocity (checked by the closing tests), hence the signs.
    const double grip = std::clamp(finger_command.grip_N, 0.0, h.max_grip_N);
    for (int pad = 0; pad < 2; ++pad) {
      btGeneric6DofSpring2Constraint* joint = finger_joints[pad];
      switch (finger_command.mode) {
        case FingerMode::open:
          joint->enableMotor(0, true);
          joint->setTargetVelocity(0, h.closing_speed_m_s);
          joint->setMaxMotorForce(0, h.finger_motor_force_N);
          break;
        case FingerMode::close:
          joint->enableMotor(0, true);
          joint->setTargetVelocity(0, -h.closing_speed_m_s);
          joint->setMaxMotorForce(0, grip);
          break;
        case FingerMode::force: {
          joint->enableMotor(0, false);
          const Eigen::Vector3d closing_W =
              hand_pose().linear() * R_H_P(pad).col(2);
          // Both fingers are geared together in a real parallel gripper; here a stiff
          // centring spring on the fingers' mean position stands in for the gearing, so
          // round-off in the two equal forces cannot walk the grasp sideways. It pushes the
          // two fingers the same way along x_H, so it changes no pad's force at rest.
          const Eigen::Vector3d centring_W = hand_pose().linear() * Eigen::Vector3d::UnitX() *
                                            finger_centring_force_N();
          fingers[pad]->applyCentralForce(to_bt(Eigen::Vector3d(grip * closing_W + centring_W)));
          break;
        }
      }
    }
  }

  /// Force of the centring spring on each finger, along x_H [N].
  double finger_centring_force_N() const {
    constexpr double kStiffness_N_per_m = 500.0;
    constexpr double kDamping_N_s_per_m = 5.0;
    const Eigen::Isometry3d T_H_W = hand_pose().inverse();
    double centre_m = 0.0;
    double centre_m_s = 0.0;
    for (const btRigidBody* f : fingers) {
      centre_m += 0.5 * (T_H_W * to_eigen(f->getCenterOfMassPosition())).x();
      centre_m_s += 0.5 * (T_H_W.linear() * to_eigen(f->getLinearVelocity() -
                                                      palm->getLinearVelocity())).x();
    }
    return -kStiffness_N_per_m * centre_m - kDamping_N_s_per_m * centre_m_s;
  }

  Eigen::Isometry3d hand_pose() const {
    return to_eigen(palm->getWorldTransform()) * T_palm_H;
  }

  void step() {
    // The arm reaches the target at the end of this step; Bullet derives its velocity.
    arm->getMotionState()->setWorldTransform(to_bt(target_T_W_H * T_H_S));
    apply_finger_command();
    apply_pending_torque();
    const auto start = std::chrono::steady_clock::now();
    world->stepSimulation(spec.world.time_step_s, 0, spec.world.time_step_s);
    bullet_wall_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    time_s += spec.world.time_step_s;
  }

  /// A torque on the object for this step, as the angular impulse it gives: Bullet 3.24's
  /// contact and friction rows read a body's angular velocity without its external torque
  /// impulse (btSequentialImpulseConstraintSolver::setupFrictionConstraint adds the force
  /// impulse only), so a torque applied with applyTorque is invisible to friction, which
  /// then never stops the spin it causes.
  void apply_pending_torque() {
    if (pending_torque_W.isZero()) return;
    const btVector3 dw = object->getInvInertiaTensorWorld() * to_bt(pending_torque_W) *
                         btScalar(spec.world.time_step_s);
    object->setAngularVelocity(object->getAngularVelocity() + dw);
    pending_torque_W.setZero();
  }

  /// Calls `visit(point, sign)` for every contact point between `a` and `b` from the last
  /// step; `sign` = +1 when `a` is the manifold's body 0 (Bullet applies +n_B impulse to it).
  template <class Visit>
  void for_each_contact(const btCollisionObject* a, const btCollisionObject* b,
                        Visit&& visit) const {
    const int n = dispatcher->getNumManifolds();
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* m = dispatcher->getInternalManifoldPointer()[i];
      double sign;
      if (m->getBody0() == a && m->getBody1() == b) {
        sign = 1.0;
      } else if (m->getBody0() == b && m->getBody1() == a) {
        sign = -1.0;
      } else {
        continue;
      }
      for (int k = 0; k < m->getNumContacts(); ++k) visit(m->getContactPoint(k), sign, m);
    }
  }

  Eigen::Isometry3d pad_pose_W(int pad) const {
    return to_eigen(pads[pad]->getWorldTransform()) * T_F_P[pad];
  }

  void pad_contacts(int pad, std::vector<TactileContact>& out) const {
    out.clear();
    const btRigidBody* finger = pads[pad];
    const Eigen::Isometry3d T_W_P = pad_pose_W(pad);
    const Eigen::Isometry3d T_P_W = T_W_P.inverse();
    const double inv_dt = 1.0 / spec.world.time_step_s;
    const HandSpec& h = spec.hand;
    for_each_contact(finger, object, [&](const btManifoldPoint& cp, double sign,
                                         const btPersistentManifold*) {
      // SPEC §3.1: normal impulse plus both friction impulses, as a vector.
      const btVector3 impulse_on_body0 = cp.m_normalWorldOnB * cp.m_appliedImpulse +
                                         cp.m_lateralFrictionDir1 * cp.m_appliedImpulseLateral1 +
                                         cp.m_lateralFrictionDir2 * cp.m_appliedImpulseLateral2;
      const Eigen::Vector3d f_W = sign * to_eigen(impulse_on_body0) * inv_dt;
      if (f_W.squaredNorm() == 0.0) return;
      const btVector3& p = sign > 0 ? cp.m_positionWorldOnA : cp.m_positionWorldOnB;
      TactileContact c;
      c.p_P = T_P_W * to_eigen(p);
      c.f_P = T_P_W.linear() * f_W;
      const int col = std::clamp(
          static_cast<int>(std::floor((c.p_P.x() / h.pad_width_m + 0.5) * h.taxels_y)), 0,
          h.taxels_y - 1);
      const int row = std::clamp(
          static_cast<int>(std::floor((c.p_P.y() / h.pad_height_m + 0.5) * h.taxels_z)), 0,
          h.taxels_z - 1);
      c.taxel = row * h.taxels_y + col;
      out.push_back(c);
    });
  }

  Wrench wrist_wrench() const {
    // From the feedback of body A (the palm: Bullet leaves the kinematic arm's angular terms
    // unset): the arm pushes the palm with f_A and torque tau_A about the palm's centre of
    // mass, so the hand pushes the arm with -f_A and, about the sensor origin S,
    // -(tau_A + (c_palm - p_S) x f_A).
    const Eigen::Isometry3d T_W_S = to_eigen(arm->getWorldTransform());
    const Eigen::Vector3d f_A = to_eigen(wrist_feedback.m_appliedForceBodyA);
    const Eigen::Vector3d tau_A = to_eigen(wrist_feedback.m_appliedTorqueBodyA);
    const Eigen::Vector3d r = to_eigen(palm->getCenterOfMassPosition()) - T_W_S.translation();
    Wrench w;
    w.f_S = -(T_W_S.linear().transpose() * f_A);
    w.tau_S = -(T_W_S.linear().transpose() * (tau_A + r.cross(f_A)));
    return w;
  }

  double table_normal_force_N() const {
    double total = 0.0;
    for_each_contact(object, table, [&](const btManifoldPoint& cp, double,
                                        const btPersistentManifold*) {
      total += cp.m_appliedImpulse;
    });
    return total / spec.world.time_step_s;
  }

  std::string failure() const {
    std::ostringstream os;
    for (const btRigidBody* b : {object, palm, fingers[0], fingers[1], pads[0], pads[1]}) {
      const btVector3& p = b->getWorldTransform().getOrigin();
      const btVector3& v = b->getLinearVelocity();
      const btVector3& w = b->getAngularVelocity();
      const bool finite = std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()) &&
                          std::isfinite(v.length2()) && std::isfinite(w.length2());
      const char* what = b == object ? "object" : b == palm ? "palm" : "finger";
      if (!finite) {
        os << "non-finite state of the " << what << " at t = " << time_s << " s";
        return os.str();
      }
      if (v.length() > spec.world.max_speed_m_s) {
        os << "explosion: " << what << " speed " << v.length() << " m/s > "
           << spec.world.max_speed_m_s << " m/s at t = " << time_s << " s";
        return os.str();
      }
    }
    const double z = object->getWorldTransform().getOrigin().z();
    if (z < -geometry.half_extent_W.z()) {
      os << "tunnelling: object centre " << z << " m below the table top at t = " << time_s
         << " s";
      return os.str();
    }
    return {};
  }
};

PinchScene::PinchScene(const SceneSpec& spec) : impl_(std::make_unique<Impl>(spec)) {}
PinchScene::~PinchScene() {
  // Constraints must leave the world before the bodies they join.
  for (auto& c : impl_->constraints) impl_->world->removeConstraint(c.get());
  for (auto& b : impl_->bodies) impl_->world->removeRigidBody(b.get());
}

void PinchScene::set_hand_target(const Eigen::Isometry3d& T_W_H) { impl_->target_T_W_H = T_W_H; }
void PinchScene::command_fingers(const FingerCommand& command) { impl_->finger_command = command; }

void PinchScene::set_object_mass(double mass_kg) {
  if (!(mass_kg > 0.0)) throw std::invalid_argument("set_object_mass: mass must be > 0");
  const double scale = mass_kg / impl_->object_base_mass_kg;
  impl_->object->setMassProps(mass_kg, to_bt(Eigen::Vector3d(impl_->object_base_inertia * scale)));
  impl_->object->updateInertiaTensor();
}

void PinchScene::apply_object_force(const Eigen::Vector3d& f_W) {
  impl_->object->applyCentralForce(to_bt(f_W));
}

void PinchScene::apply_object_torque(const Eigen::Vector3d& tau_W) {
  impl_->pending_torque_W += tau_W;
}

void PinchScene::step() { impl_->step(); }
double PinchScene::time_s() const { return impl_->time_s; }
double PinchScene::time_step_s() const { return impl_->spec.world.time_step_s; }
const ObjectGeometry& PinchScene::object_geometry() const { return impl_->geometry; }
std::vector<BodySurface> PinchScene::body_surfaces() const {
  const Impl& s = *impl_;
  std::vector<BodySurface> out;
  const auto add = [&](const btRigidBody* body, BodyRole role) {
    BodySurface b;
    append_shape_surface(*body->getCollisionShape(), Eigen::Isometry3d::Identity(), b.surface_B);
    b.T_W_B = to_eigen(body->getWorldTransform());
    b.role = role;
    out.push_back(std::move(b));
  };
  add(s.table, BodyRole::table);
  add(s.object, BodyRole::target);
  add(s.palm, BodyRole::hand);
  for (int pad = 0; pad < 2; ++pad) {
    add(s.pads[pad], BodyRole::hand);
    if (s.fingers[pad] != s.pads[pad]) add(s.fingers[pad], BodyRole::hand);
  }
  return out;
}

RayBodyGeometry PinchScene::object_surface_B() const {
  RayBodyGeometry g;
  append_shape_surface(*impl_->object->getCollisionShape(), Eigen::Isometry3d::Identity(), g);
  return g;
}
Eigen::Isometry3d PinchScene::initial_hand_pose_W() const { return impl_->initial_T_W_H; }
void PinchScene::tactile_contacts(int pad, std::vector<TactileContact>& out) const {
  if (pad != 0 && pad != 1) throw std::invalid_argument("tactile_contacts: pad sensor must be 0 or 1");
  impl_->pad_contacts(pad, out);
}
Eigen::Isometry3d PinchScene::tactile_pose_W(int pad) const {
  if (pad != 0 && pad != 1) throw std::invalid_argument("tactile_pose_W: pad sensor must be 0 or 1");
  return impl_->pad_pose_W(pad);
}
Wrench PinchScene::wrist_wrench() const { return impl_->wrist_wrench(); }

BodyState PinchScene::object_state() const {
  BodyState s;
  s.T_W_B = to_eigen(impl_->object->getWorldTransform());
  s.v_W = to_eigen(impl_->object->getLinearVelocity());
  s.w_W = to_eigen(impl_->object->getAngularVelocity());
  return s;
}

Eigen::Isometry3d PinchScene::hand_pose_W() const { return impl_->hand_pose(); }

double PinchScene::finger_opening_m() const {
  const Eigen::Isometry3d T_H_W = impl_->hand_pose().inverse();
  double opening = 0.0;
  for (int pad = 0; pad < 2; ++pad) {
    const Eigen::Isometry3d T_W_P =
        to_eigen(impl_->pads[pad]->getWorldTransform()) * impl_->T_F_P[pad];
    opening += std::abs((T_H_W * T_W_P).translation().x());
  }
  return opening;
}

double PinchScene::table_normal_force_N() const { return impl_->table_normal_force_N(); }
std::string PinchScene::failure() const { return impl_->failure(); }
double PinchScene::physics_wall_s() const { return impl_->bullet_wall_s; }

}  // namespace griplab::engine
