#include "experiments/hold_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace griplab::experiments {

void HoldChecks::add(const engine::HandScene& scene, double object_mass_kg, double mu,
                     double gravity_z_m_s2) {
  Eigen::Vector3d on_object_W = Eigen::Vector3d::Zero();
  for (int f = 0; f < scene.tactile_sensor_count(); ++f) {
    scene.tip_contacts(f, contacts_);
    for (const engine::BodyContact& c : contacts_) {
      if (!(c.normal_N > 0.0)) continue;
      on_object_W -= c.f_W();  // the link's contact force, read from the link's side
      worst_cone_ = std::max(worst_cone_, c.friction_W.norm() / (mu * c.normal_N));
    }
  }
  const Eigen::Vector3d weight_W(0.0, 0.0, object_mass_kg * gravity_z_m_s2);
  worst_balance_ = std::max(worst_balance_, (on_object_W + weight_W).norm() / weight_W.norm());
  measured_ = true;
}

std::vector<double> HoldChecks::measures() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return measured_ ? std::vector<double>{worst_balance_, worst_cone_} : std::vector<double>{nan, nan};
}

}  // namespace griplab::experiments
