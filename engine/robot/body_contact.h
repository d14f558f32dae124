#pragma once
// Bodies of a multibody world (multibody_world.h) and the contacts they make, as plain values.
//
// Every collision object of the world has a BodyId: the table, each rigid object and each
// link of an articulated hand. Ids are small integers assigned in creation order, never
// reused within one world.
//
// Sign convention, stated once: a BodyContact is read from the side of one body B (the body
// asked about). `n_W` is the unit contact normal pointing from the OTHER body into B, i.e. the
// direction in which the other body pushes B; `f_W` is the total force the other body exerts
// ON B at the point (normal plus friction), so a pressed contact has normal_N = f_W . n_W > 0
// and `friction_W` = f_W - normal_N n_W lies in the contact plane. Forces are the solver's
// impulses of the last step divided by the fixed step (SPEC §3.1).

#include <Eigen/Core>

namespace griplab::engine {

struct BodyId {
  int value = -1;
  friend bool operator==(BodyId, BodyId) = default;
  [[nodiscard]] bool valid() const { return value >= 0; }
};

struct BodyContact {
  BodyId other;                                          ///< the body touching B
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();         ///< contact point on B's surface [m]
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();        ///< unit normal, from other into B
  double normal_N = 0.0;                                 ///< normal force on B, >= 0 [N]
  Eigen::Vector3d friction_W = Eigen::Vector3d::Zero();  ///< friction force on B [N]
  double separation_m = 0.0;  ///< signed distance of the surfaces (< 0: penetrating) [m]

  [[nodiscard]] Eigen::Vector3d f_W() const { return normal_N * n_W + friction_W; }
};

}  // namespace griplab::engine
