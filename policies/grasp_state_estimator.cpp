#include "policies/grasp_state_estimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace griplab::policies {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("GraspStateEstimator: ") + what);
}

}  // namespace

GraspStateEstimator::GraspStateEstimator(const GraspStateEstimatorSettings& settings) : settings_(settings) {
  require(settings.mu_min > 0.0 && std::isfinite(settings.mu_min), "mu_min must be finite and > 0");
  require(settings.mu_init >= settings.mu_min && std::isfinite(settings.mu_init), "mu_init must be >= mu_min");
  require(settings.G_init_N >= 0.0 && std::isfinite(settings.G_init_N), "G_init must be finite and >= 0");
  require(settings.mu_window >= 1 && settings.mu_window <= kMaxWindow, "mu_window must be in [1, 100000]");
  require(settings.G_window >= 1 && settings.G_window <= kMaxWindow, "G_window must be in [1, 100000]");
  require(settings.gravity_m_s2 > 0.0 && std::isfinite(settings.gravity_m_s2), "g must be finite and > 0");
  mu_ring_.values.resize(static_cast<size_t>(settings.mu_window));
  G_ring_.values.resize(static_cast<size_t>(settings.G_window));
  reset();
}

void GraspStateEstimator::reset() {
  mu_ring_.clear();
  G_ring_.clear();
  mu_hat_ = settings_.mu_init;
  G_hat_W_ = Eigen::Vector3d(0.0, 0.0, settings_.G_init_N);
  mu_ = mu_hat_;
  G_W_ = G_hat_W_;
}

void GraspStateEstimator::update(std::span<const MeasuredContact> in_touch, double hand_acceleration_up_m_s2) {
  if (!in_touch.empty()) {
    double ratio = 0.0;
    Eigen::Vector3d sum_W = Eigen::Vector3d::Zero();
    for (const MeasuredContact& c : in_touch) {
      if (c.normal_N > 0.0) ratio = std::max(ratio, c.tangential_N.norm() / c.normal_N);
      sum_W += c.f_W;
    }
    const double g = settings_.gravity_m_s2;
    // g + a > 0 unless the hand falls faster than gravity; there Eq. 5 has no meaning and the
    // last estimate stands.
    mu_hat_ = ratio;
    if (g + hand_acceleration_up_m_s2 > 0.1 * g) G_hat_W_ = g / (g + hand_acceleration_up_m_s2) * sum_W;
  }
  push(mu_ring_, mu_hat_);
  push(G_ring_, G_hat_W_);
  double mu_max = 0.0;
  for (size_t i = 0; i < mu_ring_.count; ++i) mu_max = std::max(mu_max, mu_ring_.values[i]);
  Eigen::Vector3d G_sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < G_ring_.count; ++i) G_sum += G_ring_.values[i];
  mu_ = std::max(mu_max, settings_.mu_min);
  G_W_ = G_sum / static_cast<double>(G_ring_.count);
}

}  // namespace griplab::policies
