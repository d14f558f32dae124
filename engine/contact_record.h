#pragma once
// One contact between a tactile pad and the object, as a plain value (SPEC §3.1).
//
// Pad frame P: origin at the centre of the pad's sensing surface, z_P the surface's outward
// normal (from the pad towards the object), y_P the hand's z (up on a level hand), and
// x_P = y_P x z_P. The frame is fixed to the finger, so readings do not depend on Bullet's
// per-step friction directions.
//
// Sign convention, stated once: `f_P` is the force the OBJECT exerts ON THE PAD. A pressed
// pad has f_P.z < 0, and `normal_N` = -f_P.z >= 0 is the compressive normal force.
// `shear_P` = (f_P.x, f_P.y): an object hanging in a level grasp drags the pads down, so its
// weight shows as negative y shear.

#include <Eigen/Core>

namespace griplab::engine {

struct TactileContact {
  Eigen::Vector3d p_P = Eigen::Vector3d::Zero();  ///< contact point on the pad, pad frame [m]
  Eigen::Vector3d f_P = Eigen::Vector3d::Zero();  ///< force on the pad, pad frame [N]
  /// Unit contact normal from the object into the pad, pad frame: -z_P for a flat pad face,
  /// tilted where a rounded fingertip touches with its side.
  Eigen::Vector3d n_P = -Eigen::Vector3d::UnitZ();
  int taxel = -1;                                 ///< taxel index, row-major (z rows, y columns)

  [[nodiscard]] double normal_N() const { return -f_P.z(); }
  [[nodiscard]] Eigen::Vector2d shear_P() const { return f_P.head<2>(); }
};

}  // namespace griplab::engine
