#include "experiments/sensor_sampler.h"

#include "engine/field_check.h"
#include "engine/input_error.h"

#include <algorithm>
#include <cmath>

namespace griplab::experiments {

std::vector<std::string> SensorSuite::validate() const {
  std::vector<std::string> problems = wrist_force.validate("sensors.wrist");
  for (auto& p : wrist_torque.validate("sensors.wrist_torque")) problems.push_back(p);
  for (auto& p : tactile.validate("sensors.tactile")) problems.push_back(p);
  return problems;
}

void require_valid(const TrialProtocol& protocol, const SensorSuite& sensors, double dt_s) {
  std::vector<std::string> problems = protocol.validate(dt_s);
  for (auto& p : sensors.validate()) problems.push_back(p);
  if (!problems.empty()) throw InputError(engine::join_problems(problems));
}

long steps_per_sample(double rate_Hz, double dt_s) {
  return std::max(1L, std::lround(1.0 / (rate_Hz * dt_s)));
}

SensorSampler::SensorSampler(const SensorSuite& sensors, double dt_s, int tactile_sensors,
                             std::uint64_t seed)
    : sensors_(sensors),
      tactile_every_(steps_per_sample(sensors.tactile.rate_Hz, dt_s)),
      wrist_every_(steps_per_sample(sensors.wrist_force.rate_Hz, dt_s)),
      rng_(seed),
      tactile_(static_cast<std::size_t>(tactile_sensors)),
      T_W_T_(static_cast<std::size_t>(tactile_sensors), Eigen::Isometry3d::Identity()) {
  observation_.tactile.resize(tactile_.size());
}

void SensorSampler::sample(long k, const engine::Scene& scene,
                           std::span<const engine::PadTotals> ideal, bool taring) {
  if (k % tactile_every_ == 0) {
    for (std::size_t i = 0; i < tactile_.size(); ++i) {
      tactile_[i] = engine::measure_pad(ideal[i], sensors_.tactile, rng_);
      T_W_T_[i] = scene.tactile_pose_W(static_cast<int>(i));
    }
  }
  if (k % wrist_every_ == 0) {
    const engine::Wrench ideal_wrench = scene.wrist_wrench();
    // Tared on the hand hanging open in the air, at every sample until the fingers close.
    if (taring) tare_ = ideal_wrench;
    wrist_ = engine::measure_wrist(ideal_wrench, tare_, sensors_.wrist_force,
                                   sensors_.wrist_torque, rng_);
  }
}

const policies::Observation& SensorSampler::observation(double t_s) {
  observation_.t_s = t_s;
  observation_.wrist.f_S = wrist_.wrench.f_S;
  observation_.wrist.tau_S = wrist_.wrench.tau_S;
  observation_.wrist.load_N = wrist_.load_N();
  for (std::size_t i = 0; i < tactile_.size(); ++i) {
    policies::TactileObservation& o = observation_.tactile[i];
    o.normal_N = tactile_[i].normal_N;
    o.shear_T = tactile_[i].shear_P;
    o.contact_normal_T = -tactile_[i].n_P;
    o.T_W_T = T_W_T_[i];
  }
  return observation_;
}

}  // namespace griplab::experiments
