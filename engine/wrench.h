#pragma once
// A force and a torque about a point, both in one frame S (the wrist sensor's, wrist_load_cell.h).

#include <Eigen/Core>

namespace griplab::engine {

struct Wrench {
  Eigen::Vector3d f_S = Eigen::Vector3d::Zero();    ///< force [N]
  Eigen::Vector3d tau_S = Eigen::Vector3d::Zero();  ///< torque about S's origin [N m]
};

}  // namespace griplab::engine
