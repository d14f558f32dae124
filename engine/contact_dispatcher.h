#pragma once
// Internal to engine/ (exposes Bullet types).
//
// A collision dispatcher whose contact manifolds keep points up to a set distance
// (world.contact_breaking_threshold_m) instead of Bullet's global gContactBreakingThreshold,
// which would be shared by every world in the process.

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

namespace griplab::engine {

class ContactDispatcher final : public btCollisionDispatcher {
 public:
  ContactDispatcher(btCollisionConfiguration* config, double breaking_threshold_m)
      : btCollisionDispatcher(config), breaking_threshold_m_(breaking_threshold_m) {}

  btPersistentManifold* getNewManifold(const btCollisionObject* b0,
                                       const btCollisionObject* b1) override {
    btPersistentManifold* manifold = btCollisionDispatcher::getNewManifold(b0, b1);
    manifold->setContactBreakingThreshold(btScalar(breaking_threshold_m_));
    return manifold;
  }

 private:
  double breaking_threshold_m_;
};

}  // namespace griplab::engine
