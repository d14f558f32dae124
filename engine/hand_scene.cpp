#include "engine/hand_scene.h"

#include "engine/bullet_object_shape.h"
#include "engine/camera/world_mirror.h"
#include "engine/field_check.h"
#include "engine/frame_align.h"
#include "engine/input_error.h"
#include "engine/robot/bullet_convert.h"
#include "engine/robot/multibody_world_internal.h"
#include "engine/rotation_rpy.h"
#include "engine/scene_placement.h"
#include "engine/table_placement.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace griplab::engine {

std::string palm_pose_problem(const std::vector<double>& palm_pose) {
  if (palm_pose.empty()) return {};
  const bool finite = std::all_of(palm_pose.begin(), palm_pose.end(), [](double v) { return std::isfinite(v); });
  if (palm_pose.size() != 6 || !finite) {
    return "scene.palm_pose: expected 6 finite numbers [x, y, z, roll, pitch, yaw] (m, rad), or []";
  }
  if (std::abs(palm_pose[0]) > 1.0 || std::abs(palm_pose[1]) > 1.0 || std::abs(palm_pose[2]) > 1.0) {
    return "scene.palm_pose: the palm must be within 1 m of the target";
  }
  return {};
}

std::vector<std::string> HandSceneSpec::validate() const {
  std::vector<std::string> problems = world.validate();
  for (auto& p : object.validate()) problems.push_back(p);
  if (!hand) problems.emplace_back("hand.card: no articulated hand given");
  FieldCheck scene("scene");
  scene.require(std::isfinite(object_yaw_rad), "object_yaw_rad", object_yaw_rad, "must be finite");
  scene.require(grasp_height_m == -1.0 || grasp_height_m > 0.0, "grasp_height_m", grasp_height_m,
                "must be -1 (the centre of mass) or > 0");
  if (std::string why = palm_pose_problem(palm_pose); !why.empty()) problems.push_back(why);
  if (palm_T_W_B && !palm_T_W_B->matrix().allFinite()) problems.push_back("the predicted palm pose is not finite");
  scene.non_negative("placement_margin_m", placement_margin_m);
  scene.non_negative("keep_out_radius_m", keep_out_radius_m);
  for (auto& p : std::move(scene).problems()) problems.push_back(p);
  for (const ObjectSpec& o : others) {
    for (auto& p : o.validate()) problems.push_back("scene.other_objects \"" + o.name + "\": " + p);
  }
  if (others.size() > kMaxOtherObjects) {
    problems.push_back("scene.other_objects: " + std::to_string(others.size()) + " objects: at most " +
                       std::to_string(kMaxOtherObjects));
  }
  return problems;
}

struct HandScene::Impl {
  HandSceneSpec spec;
  BulletObjectShape object_shape;  // outlives the world that holds its body
  std::vector<BulletObjectShape> other_shapes;  // likewise, for the other objects
  MultibodyWorld world;
  std::unique_ptr<ArticulatedHand> hand;
  BodyId object;
  btRigidBody* object_body = nullptr;
  std::vector<btRigidBody*> other_bodies;
  std::vector<BodyId> other_ids;
  Eigen::Vector3d object_base_inertia = Eigen::Vector3d::Ones();
  Eigen::Vector3d pending_force_W = Eigen::Vector3d::Zero();
  Eigen::Isometry3d initial_T_W_B = Eigen::Isometry3d::Identity();
  std::vector<int> tip_links;
  std::vector<int> card_to_hand;  ///< hand joint index of each card posture entry
  mutable std::vector<BodyContact> scratch;
  mutable JointReadings joints;  ///< failure()'s buffer: read every step, allocated once

  explicit Impl(const HandSceneSpec& s) : spec(s), world(s.world) {
    build_object();
    build_hand();
  }

  /// Adds a dynamic rigid body for `o` with `shape` at `placed`, friction o.mu_table with the
  /// table.
  std::pair<BodyId, btRigidBody*> add_rigid_object(const ObjectSpec& o, const BulletObjectShape& shape,
                                                   const TablePlacement& placed) {
    MultibodyWorld::Impl& w = world.internals();
    btRigidBody::btRigidBodyConstructionInfo info(o.mass_kg, nullptr, shape.compound.get(),
                                                  bt::to_bt(shape.principal_inertia_kgm2));
    info.m_startWorldTransform = bt::to_bt(placed.T_W_B);
    w.rigid_bodies.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* body = w.rigid_bodies.back().get();
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setRestitution(o.restitution);
    w.world->addRigidBody(body);
    const BodyId id = w.register_body(body);
    world.set_pair_friction(id, world.table(), o.mu_table);
    return {id, body};
  }

  void build_object() {
    object_shape = build_object_shape(spec.object, spec.world.contact_margin_m);
    object_base_inertia = object_shape.principal_inertia_kgm2;
    const TablePlacement placed = place_on_table(object_shape, spec.object_yaw_rad);
    std::tie(object, object_body) = add_rigid_object(spec.object, object_shape, placed);
    build_others(placed);
  }

  /// The other objects (scene_placement.h); an object-object pair takes the smaller of the
  /// two objects' mu_table.
  void build_others(const TablePlacement& target) {
    if (spec.others.empty()) return;
    std::vector<DistanceGeometry> geometry;
    geometry.reserve(spec.others.size());
    for (const ObjectSpec& o : spec.others) {
      other_shapes.push_back(build_object_shape(o, spec.world.contact_margin_m));
      geometry.emplace_back(o);
    }
    std::vector<PlaceableObject> placeable;
    for (std::size_t i = 0; i < spec.others.size(); ++i) {
      placeable.push_back({&other_shapes[i], &geometry[i], spec.others[i].name});
    }
    const std::vector<TablePlacement> placed =
        place_around(target, DistanceGeometry(spec.object), placeable,
                     {spec.placement_margin_m, spec.keep_out_radius_m, spec.placement_seed});
    std::vector<BodyId> ids{object};
    std::vector<double> mu_table{spec.object.mu_table};
    for (std::size_t i = 0; i < placed.size(); ++i) {
      const auto [id, body] = add_rigid_object(spec.others[i], other_shapes[i], placed[i]);
      for (std::size_t j = 0; j < ids.size(); ++j) {
        world.set_pair_friction(id, ids[j], std::min(spec.others[i].mu_table, mu_table[j]));
      }
      ids.push_back(id);
      mu_table.push_back(spec.others[i].mu_table);
      other_bodies.push_back(body);
      other_ids.push_back(id);
    }
  }

  /// The palm pose given by spec.palm_pose (HandSceneSpec).
  Eigen::Isometry3d palm_pose_T_W_B() const {
    const std::vector<double>& p = spec.palm_pose;
    const TablePlacement placed = place_on_table(object_shape, spec.object_yaw_rad);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = rotation_from_rpy(p[3], p[4], p[5]).toRotationMatrix();
    T.translation() = placed.T_W_B.translation() + Eigen::Vector3d(p[0], p[1], p[2]);
    return T;
  }

  /// The palm pose of the top pre-grasp (header comment), from the pre-grasp posture's pads.
  Eigen::Isometry3d pregrasp_T_W_B(const ArticulatedHand& h) const {
    const HandCardSpec& c = spec.hand->card;
    Eigen::Vector3d thumb_B = Eigen::Vector3d::Zero();
    Eigen::Vector3d others_B = Eigen::Vector3d::Zero();
    int others = 0;
    const Eigen::Isometry3d T_B_W = h.base_pose_W().inverse();
    for (std::size_t f = 0; f < c.fingers.size(); ++f) {
      const std::vector<int>& used = spec.grasp_fingers;
      if (!used.empty() && std::find(used.begin(), used.end(), static_cast<int>(f)) == used.end()) continue;
      const Eigen::Vector3d p_B =
          T_B_W * (h.link_pose_W(tip_links[f]) * c.fingers[f].T_L_T).translation();
      if (c.fingers[f].name == "thumb") {
        thumb_B = p_B;
      } else {
        others_B += p_B;
        ++others;
      }
    }
    others_B /= std::max(others, 1);
    const Eigen::Vector3d centre_B = 0.5 * (thumb_B + others_B);
    const Eigen::Vector3d axis_B = others_B - thumb_B;

    const TablePlacement placed = place_on_table(object_shape, spec.object_yaw_rad);
    const Eigen::Vector3d extent = placed.hi_W - placed.lo_W;
    const Eigen::Vector3d short_W = extent.x() <= extent.y() ? Eigen::Vector3d::UnitX()
                                                             : Eigen::Vector3d::UnitY();
    const double com_z = placed.T_W_B.translation().z();
    const double height = spec.grasp_height_m > 0.0 ? spec.grasp_height_m
                                                    : std::max(com_z, kMinGraspHeight_m);
    Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
    T_W_B.linear() = align(axis_B, Eigen::Vector3d::UnitZ(), short_W, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d over_W = spec.grasp_centre == GraspCentre::bounds
                                       ? Eigen::Vector3d(0.5 * (placed.lo_W + placed.hi_W))
                                       : placed.T_W_B.translation();
    const Eigen::Vector3d centre_W(over_W.x(), over_W.y(), height);
    T_W_B.translation() = centre_W - T_W_B.linear() * centre_B;
    return T_W_B;
  }

  void build_hand() {
    const HandModel& m = *spec.hand;
    HandSettings s;
    s.T_B_S = m.card.T_B_S;
    s.gains = {m.card.servo_kp_Nm_per_rad, m.card.servo_kd_Nm_s_per_rad};
    s.no_collision_pairs = m.card.self_collision_exclude;
    s.link_mu = kHandTableMu;
    hand = std::make_unique<ArticulatedHand>(world, m.robot, s);
    for (const FingerSpec& f : m.card.fingers) tip_links.push_back(hand->link_index(f.tip_link));
    for (const std::string& j : m.card.posture_joints) card_to_hand.push_back(hand->joint_index(j));
    const Eigen::VectorXd q_pre = to_hand_order(m.card.pre_grasp_posture_rad);
    hand->reset_joint_positions(q_pre);
    if (spec.palm_T_W_B) {
      initial_T_W_B = *spec.palm_T_W_B;
    } else {
      initial_T_W_B = spec.palm_pose.empty() ? pregrasp_T_W_B(*hand) : palm_pose_T_W_B();
    }
    // Rebuilt at the pre-grasp pose (the arm holds the wrist where it starts).
    hand.reset();
    s.T_W_B = initial_T_W_B;
    s.q0 = q_pre;
    hand = std::make_unique<ArticulatedHand>(world, m.robot, s);
    hand->set_flange_target(initial_T_W_B * m.card.T_B_S);
    for (int link = 0; link < hand->num_links(); ++link) {
      world.set_pair_friction(hand->link_body(link), object, spec.object.mu);
      for (std::size_t i = 0; i < other_ids.size(); ++i) {
        world.set_pair_friction(hand->link_body(link), other_ids[i], spec.others[i].mu);
      }
    }
  }

  Eigen::VectorXd to_hand_order(const Eigen::VectorXd& card_q) const {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(hand->num_joints());
    for (std::size_t i = 0; i < card_to_hand.size(); ++i) {
      q[card_to_hand[i]] = card_q[static_cast<Eigen::Index>(i)];
    }
    return q;
  }

  void check_finger(int sensor) const {
    if (sensor < 0 || sensor >= static_cast<int>(tip_links.size())) {
      throw std::invalid_argument("HandScene: no tactile sensor " + std::to_string(sensor));
    }
  }
};

HandScene::HandScene(const HandSceneSpec& spec) {
  const std::vector<std::string> problems = spec.validate();
  if (!problems.empty()) {
    throw InputError(join_problems(problems));
  }
  impl_ = std::make_unique<Impl>(spec);
}

HandScene::~HandScene() = default;

void HandScene::step() {
  Impl& s = *impl_;
  if (!s.pending_force_W.isZero()) {
    s.object_body->applyCentralForce(bt::to_bt(s.pending_force_W));
    s.pending_force_W.setZero();
  }
  s.world.step();
}

double HandScene::time_s() const { return impl_->world.time_s(); }

std::vector<BodySurface> HandScene::body_surfaces() const {
  const Impl& s = *impl_;
  std::vector<BodySurface> out;
  for (std::size_t id = 0; id < s.world.internals().bodies.size(); ++id) {
    const BodyId body{static_cast<int>(id)};
    if (s.world.internals().bodies[id] == nullptr) continue;
    BodySurface b{collision_surface(s.world, body), collision_pose_W(s.world, body), BodyRole::hand};
    if (body == s.world.table()) b.role = BodyRole::table;
    if (body == s.object) b.role = BodyRole::target;
    if (std::find(s.other_ids.begin(), s.other_ids.end(), body) != s.other_ids.end()) b.role = BodyRole::other_object;
    out.push_back(std::move(b));
  }
  return out;
}
double HandScene::time_step_s() const { return impl_->world.time_step_s(); }

void HandScene::set_hand_target(const Eigen::Isometry3d& T_W_H) {
  impl_->hand->set_flange_target(T_W_H * impl_->spec.hand->card.T_B_S);
}

Eigen::Isometry3d HandScene::initial_hand_pose_W() const { return impl_->initial_T_W_B; }
Eigen::Isometry3d HandScene::hand_pose_W() const { return impl_->hand->base_pose_W(); }
int HandScene::tactile_sensor_count() const { return static_cast<int>(impl_->tip_links.size()); }

void HandScene::tactile_contacts(int sensor, std::vector<TactileContact>& out) const {
  const Impl& s = *impl_;
  s.check_finger(sensor);
  out.clear();
  s.hand->link_contacts(s.tip_links[static_cast<std::size_t>(sensor)], s.scratch);
  const Eigen::Isometry3d T_T_W = tactile_pose_W(sensor).inverse();
  for (const BodyContact& c : s.scratch) {
    if (!(c.other == s.object) || !(c.normal_N > 0.0)) continue;
    TactileContact t;
    t.p_P = T_T_W * c.p_W;
    t.f_P = T_T_W.linear() * c.f_W();
    t.n_P = T_T_W.linear() * c.n_W;  // from the object into the fingertip
    out.push_back(t);
  }
}

Eigen::Isometry3d HandScene::tactile_pose_W(int sensor) const {
  const Impl& s = *impl_;
  s.check_finger(sensor);
  const auto f = static_cast<std::size_t>(sensor);
  return s.hand->link_pose_W(s.tip_links[f]) * s.spec.hand->card.fingers[f].T_L_T;
}

Wrench HandScene::wrist_wrench() const { return impl_->hand->wrist_wrench(); }

namespace {

BodyState state_of(const btRigidBody& b) {
  BodyState st;
  st.T_W_B = bt::to_eigen(b.getWorldTransform());
  st.v_W = bt::to_eigen(b.getLinearVelocity());
  st.w_W = bt::to_eigen(b.getAngularVelocity());
  return st;
}

}  // namespace

BodyState HandScene::object_state() const { return state_of(*impl_->object_body); }

void HandScene::set_object_mass(double mass_kg) {
  Impl& s = *impl_;
  const double scale = mass_kg / s.spec.object.mass_kg;
  s.object_body->setMassProps(mass_kg, bt::to_bt(Eigen::Vector3d(scale * s.object_base_inertia)));
}

void HandScene::apply_object_force(const Eigen::Vector3d& f_W) { impl_->pending_force_W += f_W; }

double HandScene::table_normal_force_N() const {
  const Impl& s = *impl_;
  s.world.contacts(s.object, s.scratch);
  double total = 0.0;
  for (const BodyContact& c : s.scratch) {
    if (c.other == s.world.table()) total += c.normal_N;
  }
  return total;
}

std::string HandScene::failure() const {
  const Impl& s = *impl_;
  const BodyState o = object_state();
  if (!o.T_W_B.translation().allFinite() || !o.v_W.allFinite()) return "the object's state is not finite";
  if (o.v_W.norm() > s.spec.world.max_speed_m_s) {
    std::ostringstream why;
    why << "the object moves at " << o.v_W.norm() << " m/s > world.max_speed_m_s";
    return why.str();
  }
  if (o.T_W_B.translation().z() < -0.05) return "the object fell through the table";
  for (std::size_t i = 0; i < s.other_bodies.size(); ++i) {
    const btVector3& p = s.other_bodies[i]->getWorldTransform().getOrigin();
    const btVector3& v = s.other_bodies[i]->getLinearVelocity();
    const auto named = [&](const char* why) { return "other object \"" + s.spec.others[i].name + "\" " + why; };
    if (!std::isfinite(p.x() + p.y() + p.z() + v.x() + v.y() + v.z())) return named("has a state that is not finite");
    if (v.length() > s.spec.world.max_speed_m_s) return named("moves faster than world.max_speed_m_s");
    if (p.z() < -0.05) return named("fell through the table");
  }
  s.hand->read_joints(s.joints);
  if (!s.joints.q.allFinite() || !s.joints.qdot.allFinite()) return "the hand's joint state is not finite";
  if (s.joints.qdot.cwiseAbs().maxCoeff() > 1e3) return "a hand joint spins faster than 1000 rad/s";
  return {};
}

double HandScene::physics_wall_s() const { return impl_->world.bullet_wall_s(); }

const HandCardSpec& HandScene::card() const { return impl_->spec.hand->card; }
ArticulatedHand& HandScene::hand() { return *impl_->hand; }
const ArticulatedHand& HandScene::hand() const { return *impl_->hand; }
Eigen::VectorXd HandScene::to_hand_order(const Eigen::VectorXd& q) const { return impl_->to_hand_order(q); }
void HandScene::tip_contacts(int finger, std::vector<BodyContact>& out) const {
  const Impl& s = *impl_;
  s.check_finger(finger);
  s.hand->link_contacts(s.tip_links[static_cast<std::size_t>(finger)], out);
  std::erase_if(out, [&](const BodyContact& c) { return !(c.other == s.object); });
}

int HandScene::other_object_count() const { return static_cast<int>(impl_->other_bodies.size()); }

BodyId HandScene::other_body(int i) const {
  if (i < 0 || i >= other_object_count()) throw std::invalid_argument("HandScene: no other object " + std::to_string(i));
  return impl_->other_ids[static_cast<std::size_t>(i)];
}

BodyState HandScene::other_object_state(int i) const {
  const Impl& s = *impl_;
  if (i < 0 || i >= other_object_count()) throw std::invalid_argument("HandScene: no other object " + std::to_string(i));
  return state_of(*s.other_bodies[static_cast<std::size_t>(i)]);
}

Eigen::Isometry3d HandScene::object_shape_pose_W() const {
  return object_state().T_W_B * impl_->object_shape.T_O_B.inverse();
}

Eigen::Isometry3d HandScene::other_object_shape_pose_W(int i) const {
  const BodyState s = other_object_state(i);
  return s.T_W_B * impl_->other_shapes[static_cast<std::size_t>(i)].T_O_B.inverse();
}

const MultibodyWorld& HandScene::world() const { return impl_->world; }
BodyId HandScene::object_body() const { return impl_->object; }

int HandScene::tip_link(int finger) const {
  impl_->check_finger(finger);
  return impl_->tip_links[static_cast<std::size_t>(finger)];
}

}  // namespace griplab::engine
