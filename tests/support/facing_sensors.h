#pragma once
// Two fingertip sensors facing each other across an object on the x axis, for policy tests:
// sensor 0 on the -x side, its z_T (towards the object) along +x (side = +1); sensor 1 on the
// +x side, z_T along -x (side = -1). Both have x_T = +z (world up), so a reading's shear along
// x_T is the force on the sensor along +z.

#include "policies/observation.h"

namespace griplab::test_support {

inline policies::TactileObservation facing_sensor(double side, double normal_N, double shear_up_N) {
  policies::TactileObservation t;
  Eigen::Matrix3d R;
  const Eigen::Vector3d z_T(side, 0.0, 0.0), x_T(0.0, 0.0, 1.0);
  R << x_T, z_T.cross(x_T), z_T;
  t.T_W_T.linear() = R;
  t.normal_N = normal_N;
  t.shear_T = Eigen::Vector2d(shear_up_N, 0.0);
  return t;
}

}  // namespace griplab::test_support
