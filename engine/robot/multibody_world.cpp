#include "engine/robot/multibody_world.h"

#include "engine/field_check.h"
#include "engine/input_error.h"
#include "engine/robot/bullet_convert.h"
#include "engine/robot/multibody_world_internal.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

namespace griplab::engine {
namespace {

void configure_solver(const WorldSettings& s, btContactSolverInfo& info) {
  info.m_numIterations = s.solver_iterations;
  // SPEC §3.2: two friction directions, also at rest, from the normal alone.
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_USE_WARMSTARTING |
                       SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION;
  if (s.friction_model == FrictionModel::box) {
    info.m_solverMode |= SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;
  }
  info.m_splitImpulse = s.split_impulse ? 1 : 0;  // rigid-rigid contacts only (header)
  info.m_splitImpulsePenetrationThreshold = 0.0;
  info.m_erp2 = s.split_impulse_erp;
  info.m_globalCfm = 0.0;
}

}  // namespace

btScalar PairFrictionSolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug_drawer) {
  if (!pair_mu_.empty()) {
    for (int i = 0; i < num_manifolds; ++i) {
      btPersistentManifold* m = manifolds[i];
      const auto it =
          pair_mu_.find(key(m->getBody0()->getUserIndex(), m->getBody1()->getUserIndex()));
      if (it == pair_mu_.end()) continue;
      for (int k = 0; k < m->getNumContacts(); ++k)
        m->getContactPoint(k).m_combinedFriction = it->second;
    }
  }
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info,
      debug_drawer);
}

MultibodyWorld::Impl::Impl(const WorldSettings& s) : settings(s) {
  if (const auto problems = s.validate(); !problems.empty()) throw InputError(join_problems(problems));
  collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher =
      std::make_unique<ContactDispatcher>(collision_config.get(), s.contact_breaking_threshold_m);
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<PairFrictionSolver>();
  world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                     solver.get(), collision_config.get());
  world->setGravity(btVector3(0, 0, s.gravity_z_m_s2));
  configure_solver(s, world->getSolverInfo());

  shapes.push_back(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0));
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shapes.back().get());
  rigid_bodies.push_back(std::make_unique<btRigidBody>(info));
  btRigidBody* plane = rigid_bodies.back().get();
  plane->setFriction(1.0);
  world->addRigidBody(plane);
  table = register_body(plane);
}

MultibodyWorld::Impl::~Impl() {
  for (auto& b : rigid_bodies) world->removeRigidBody(b.get());
}

BodyId MultibodyWorld::Impl::register_body(btCollisionObject* object) {
  const BodyId id{static_cast<int>(bodies.size())};
  object->setUserIndex(id.value);
  bodies.push_back(object);
  return id;
}

btRigidBody* MultibodyWorld::Impl::rigid(BodyId id) const {
  btRigidBody* body = nullptr;
  if (id.value >= 0 && id.value < static_cast<int>(bodies.size()) &&
      bodies[static_cast<std::size_t>(id.value)] != nullptr) {
    body = btRigidBody::upcast(bodies[static_cast<std::size_t>(id.value)]);
  }
  if (body == nullptr) {
    throw std::invalid_argument("MultibodyWorld: body " + std::to_string(id.value) +
                                " is not a rigid body of this world");
  }
  return body;
}

void MultibodyWorld::Impl::remove_participant(StepParticipant* p) {
  participants.erase(std::remove(participants.begin(), participants.end(), p), participants.end());
}

MultibodyWorld::MultibodyWorld(const WorldSettings& settings)
    : impl_(std::make_unique<Impl>(settings)) {}
MultibodyWorld::~MultibodyWorld() = default;

BodyId MultibodyWorld::table() const { return impl_->table; }

BodyId MultibodyWorld::add_box(const RigidBoxSpec& spec) {
  if (!(spec.size_m.minCoeff() > 0.0) || !(spec.mass_kg > 0.0) || !(spec.mu >= 0.0)) {
    throw std::invalid_argument("add_box: size, mass must be > 0 and mu >= 0");
  }
  Impl& w = *impl_;
  w.shapes.push_back(std::make_unique<btBoxShape>(bt::to_bt(Eigen::Vector3d(0.5 * spec.size_m))));
  btCollisionShape* shape = w.shapes.back().get();
  shape->setMargin(w.settings.contact_margin_m);
  btVector3 inertia;
  shape->calculateLocalInertia(spec.mass_kg, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass_kg, nullptr, shape, inertia);
  info.m_startWorldTransform = bt::to_bt(spec.T_W_B);
  w.rigid_bodies.push_back(std::make_unique<btRigidBody>(info));
  btRigidBody* body = w.rigid_bodies.back().get();
  body->setActivationState(DISABLE_DEACTIVATION);
  body->setFriction(spec.mu);
  w.world->addRigidBody(body);
  return w.register_body(body);
}

void MultibodyWorld::set_pair_friction(BodyId a, BodyId b, double mu) {
  if (!(mu >= 0.0)) throw std::invalid_argument("set_pair_friction: mu must be >= 0");
  impl_->solver->set_pair(a.value, b.value, mu);
}

void MultibodyWorld::apply_rigid_force(BodyId body, const Eigen::Vector3d& f_W) {
  impl_->rigid(body)->applyCentralForce(bt::to_bt(f_W));  // cleared after the step by Bullet
}

void MultibodyWorld::step() {
  Impl& w = *impl_;
  const double dt = w.settings.time_step_s;
  for (StepParticipant* p : w.participants) p->before_step(dt);
  const auto start = std::chrono::steady_clock::now();
  w.world->stepSimulation(dt, 0, dt);
  w.bullet_wall_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  w.time_s += dt;
}

double MultibodyWorld::time_s() const { return impl_->time_s; }
double MultibodyWorld::time_step_s() const { return impl_->settings.time_step_s; }
const WorldSettings& MultibodyWorld::settings() const { return impl_->settings; }
double MultibodyWorld::bullet_wall_s() const { return impl_->bullet_wall_s; }

Eigen::Isometry3d MultibodyWorld::rigid_pose_W(BodyId body) const {
  return bt::to_eigen(impl_->rigid(body)->getWorldTransform());
}

Eigen::Vector3d MultibodyWorld::rigid_velocity_W(BodyId body) const {
  return bt::to_eigen(impl_->rigid(body)->getLinearVelocity());
}

void MultibodyWorld::contacts(BodyId body, std::vector<BodyContact>& out) const {
  out.clear();
  const double inv_dt = 1.0 / impl_->settings.time_step_s;
  btDispatcher* d = impl_->world->getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    const bool is0 = m->getBody0()->getUserIndex() == body.value;
    const bool is1 = m->getBody1()->getUserIndex() == body.value;
    if (!is0 && !is1) continue;
    // Bullet's impulses push body 0 along +normalWorldOnB (SPEC §3.1).
    const double sign = is0 ? 1.0 : -1.0;
    const BodyId other{(is0 ? m->getBody1() : m->getBody0())->getUserIndex()};
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& cp = m->getContactPoint(k);
      if (!(cp.m_appliedImpulse > 0.0) && cp.getDistance() >= 0.0) continue;
      BodyContact c;
      c.other = other;
      c.p_W = bt::to_eigen(is0 ? cp.m_positionWorldOnA : cp.m_positionWorldOnB);
      c.n_W = sign * bt::to_eigen(cp.m_normalWorldOnB);
      c.normal_N = cp.m_appliedImpulse * inv_dt;
      c.friction_W = sign * inv_dt *
                     bt::to_eigen(cp.m_lateralFrictionDir1 * cp.m_appliedImpulseLateral1 +
                                  cp.m_lateralFrictionDir2 * cp.m_appliedImpulseLateral2);
      c.separation_m = cp.getDistance();
      out.push_back(c);
    }
  }
}

}  // namespace griplab::engine
