#pragma once
// Settings of the Bullet world shared by every trial (SPEC §3). Built once, never changed
// during a trial. Every field has its unit in its name or comment and a default.

#include "engine/friction_model.h"

#include <string>
#include <vector>

namespace griplab::engine {

struct WorldSettings {
  double time_step_s = 1e-3;          ///< fixed simulation step (1 kHz)
  double gravity_z_m_s2 = -9.81;      ///< world z is up
  int solver_iterations = 30;         ///< sequential-impulse iterations per step
  /// Split impulse keeps Baumgarte position correction out of the contact impulses that the
  /// sensors read (SPEC §3.4). With it on, every penetrating contact uses the split pass.
  bool split_impulse = true;
  double split_impulse_erp = 0.1;     ///< position-correction factor of the split pass
  double contact_margin_m = 0.0005;   ///< collision margin of every convex shape
  /// Distance under which a pair keeps a contact point (each manifold's contact breaking
  /// threshold, contact_dispatcher.h) [m].
  double contact_breaking_threshold_m = 0.002;
  /// The Coulomb cone with pad patches (default) or Bullet's per-direction box (SPEC §3.2;
  /// contact_solver.h; README, "Contacts", for what each gets right and wrong).
  FrictionModel friction_model = FrictionModel::cone;
  /// A contact sliding faster than this uses the object's kinetic coefficient [m/s].
  double sliding_speed_m_s = 1e-3;
  double linear_sleep_threshold_m_s = 0.0;   ///< 0 disables deactivation: trials never sleep
  /// Bodies faster than this are an explosion: the trial becomes `invalid`.
  double max_speed_m_s = 20.0;

  /// Every bad field, as "world.<key> = <value>: <expected>"; empty when valid.
  [[nodiscard]] std::vector<std::string> validate() const;
};

}  // namespace griplab::engine
