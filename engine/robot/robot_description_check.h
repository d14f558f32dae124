#pragma once
// The physical checks of a robot description (robot_description.h): masses, inertias, joint
// axes and limits. Each problem names its link or joint.

#include "engine/robot/robot_description.h"

#include <string>
#include <vector>

namespace griplab::engine {

/// Every problem of `robot`'s values (its tree is already known to be sound); empty if none.
[[nodiscard]] std::vector<std::string> check_robot_description(const RobotDescription& robot);

/// Problems of one inertia tensor [kg m^2]: not symmetric, not positive definite, or
/// principal moments breaking the triangle inequality (each at most the sum of the others,
/// which every real mass distribution satisfies). `who` prefixes each message.
[[nodiscard]] std::vector<std::string> check_inertia(const Eigen::Matrix3d& I_kgm2,
                                                     const std::string& who);

}  // namespace griplab::engine
