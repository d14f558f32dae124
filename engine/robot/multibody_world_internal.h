#pragma once
// Internal to engine/ (exposes Bullet types): what MultibodyWorld keeps, for the code that
// builds articulated hands into it (articulated_hand.cpp).

#include "engine/contact_dispatcher.h"
#include "engine/robot/multibody_world.h"

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace griplab::engine {

/// Something that acts on the world at every step (a hand's servos, its arm): called before
/// Bullet's step with the world in its post-step state, never during the step.
class StepParticipant {
 public:
  virtual ~StepParticipant() = default;
  virtual void before_step(double dt_s) = 0;
};

/// btMultiBodyConstraintSolver with exact pair friction: before the solver builds its rows,
/// every contact point of a pair with a set coefficient gets it as its combined friction.
class PairFrictionSolver final : public btMultiBodyConstraintSolver {
 public:
  void set_pair(int body_a, int body_b, double mu) { pair_mu_[key(body_a, body_b)] = mu; }

  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                        btPersistentManifold** manifolds, int num_manifolds,
                                        btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* debug_drawer) override;

 private:
  static std::pair<int, int> key(int a, int b) { return a < b ? std::pair{a, b} : std::pair{b, a}; }
  std::map<std::pair<int, int>, double> pair_mu_;
};

struct MultibodyWorld::Impl {
  WorldSettings settings;
  double time_s = 0.0;
  double bullet_wall_s = 0.0;

  // Declaration order is destruction order reversed: the world goes before its parts.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<ContactDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<PairFrictionSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> rigid_bodies;
  /// Every collision object by BodyId value (its user index is the same id).
  std::vector<btCollisionObject*> bodies;
  std::vector<StepParticipant*> participants;
  BodyId table;

  explicit Impl(const WorldSettings& s);
  ~Impl();

  /// Gives `object` the next BodyId (stored as its user index).
  BodyId register_body(btCollisionObject* object);
  /// Forgets the object of `id` (it is leaving the world); the id is not reused.
  void unregister_body(BodyId id) { bodies.at(static_cast<std::size_t>(id.value)) = nullptr; }
  /// The rigid body behind `id`; throws std::invalid_argument if there is none.
  btRigidBody* rigid(BodyId id) const;
  void add_participant(StepParticipant* p) { participants.push_back(p); }
  void remove_participant(StepParticipant* p);
};

}  // namespace griplab::engine
