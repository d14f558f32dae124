#pragma once
// Which friction limit the contact solver enforces (SPEC §3.2).

namespace griplab::engine {

enum class FrictionModel {
  box,   ///< |f_1|, |f_2| <= mu f_n each: Bullet's own per-direction clamp
  cone,  ///< |f_t| <= mu f_n: the Coulomb cone, pads as patches (contact_solver.h; default)
};

}  // namespace griplab::engine
