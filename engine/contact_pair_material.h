#pragma once
// The friction of one pair of bodies, set explicitly on every contact point of the pair by
// the contact solver (contact_solver.h) before each step, instead of Bullet's product of two
// per-body coefficients (SPEC §3.3).

namespace griplab::engine {

struct ContactPairMaterial {
  double mu = 0.5;              ///< static Coulomb coefficient of the pair
  double mu_kinetic = 0.5;      ///< coefficient while the contact slides (<= mu)
  /// Rolling resistance as a lever arm: a contact point resists rolling with a torque of up
  /// to N x this length (Bullet's rolling-friction rows; 0 = none) [m].
  double rolling_m = 0.0;
  /// A pad contact: all points of the pair form one patch with a patch friction limit and
  /// twisting friction (contact_patch.h). Otherwise every point has its own cone.
  bool patch = false;
  /// Patch only: radius of curvature of the object at the contact, for the Hertz patch [m];
  /// 0 = flat (the geometric patch alone).
  double curvature_radius_m = 0.0;
  /// Patch only: effective modulus E* of the pad's elastomer [Pa]; 0 = rigid pad (no Hertz
  /// patch).
  double modulus_eff_Pa = 0.0;
};

}  // namespace griplab::engine
