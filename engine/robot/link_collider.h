#pragma once
// Internal to engine/ (exposes Bullet types): a multibody link's collision object that also
// skips the link pairs its hand excludes from self-collision.
//
// Bullet asks checkCollideWithOverride of both objects of every broadphase pair before it
// builds a manifold (btCollisionDispatcher::needsCollision). btMultiBodyLinkCollider's own
// override skips parent-child pairs when the link was set up with disableParentCollision;
// this one adds an explicit list of other link indices (-1 = the base) of the same body.

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <vector>

namespace griplab::engine {

class LinkCollider final : public btMultiBodyLinkCollider {
 public:
  LinkCollider(btMultiBody* body, int link) : btMultiBodyLinkCollider(body, link) {}

  /// Links of the same multibody this one never collides with.
  std::vector<int> excluded_links;

  bool checkCollideWithOverride(const btCollisionObject* other) const override {
    const btMultiBodyLinkCollider* o = btMultiBodyLinkCollider::upcast(other);
    if (o != nullptr && o->m_multiBody == m_multiBody &&
        std::find(excluded_links.begin(), excluded_links.end(), o->m_link) !=
            excluded_links.end()) {
      return false;
    }
    return btMultiBodyLinkCollider::checkCollideWithOverride(other);
  }
};

}  // namespace griplab::engine
