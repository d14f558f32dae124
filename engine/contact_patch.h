#pragma once
// Twisting (torsional) friction of a pad contact patch (README, "Contacts").
//
// A pad presses on the object over a patch, not at points, so besides the tangential force
// |f_t| <= mu N it resists a twist about the contact normal. With Coulomb friction at every
// point of the patch and pressure p(r), the largest twisting torque is
//   tau_max = mu * integral |r - c| p(r) dA = mu N r_twist,
// with c the centre of pressure and r_twist the pressure-weighted mean distance from it. The
// limit surface of the patch, which couples the two, is taken as the ellipse
//   (|f_t| / (mu N))^2 + (tau / (mu N r_twist))^2 <= 1,
// the usual approximation of the exact limit surface (Howe & Cutkosky, "Practical
// force-motion models for sliding manipulation", IJRR 1996). r_twist is the larger of:
//   - the geometric patch: uniform pressure over the convex hull of the contact points
//     (a flat face on a flat pad), `uniform_patch_twist_arm_m`;
//   - a Hertzian patch of a curved object pressed into the pad's elastomer (a point contact
//     in Bullet): radius a = (3 N R / (4 E*))^(1/3), arm 3 pi a / 16 (the Hertz results,
//     Johnson, Contact Mechanics, 1985), `hertz_twist_arm_m`.
// Pure geometry, no Bullet.

#include <Eigen/Core>

#include <span>

namespace griplab::engine {

/// Mean distance from `centre` over the convex hull of `points` (2-D, in the patch plane),
/// i.e. the twist arm of a uniformly pressed patch [m]. One point: 0; points on a line: a
/// quarter of their extent (a uniformly pressed strip).
[[nodiscard]] double uniform_patch_twist_arm_m(std::span<const Eigen::Vector2d> points,
                                               const Eigen::Vector2d& centre);

/// Hertz contact radius of a sphere of radius `radius_m` pressed with `normal_N` into a
/// half-space of effective modulus `modulus_eff_Pa` (E* = E / (1 - nu^2) for a rigid object
/// on an elastic pad) [m].
[[nodiscard]] double hertz_contact_radius_m(double normal_N, double radius_m,
                                            double modulus_eff_Pa);

/// The twist arm of a Hertzian pressure distribution: 3 pi / 16 of its contact radius [m].
[[nodiscard]] double hertz_twist_arm_m(double normal_N, double radius_m, double modulus_eff_Pa);

}  // namespace griplab::engine
