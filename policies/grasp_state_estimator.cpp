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
  require(settings.mu_max >= settings.mu_init && std::isfinite(settings.mu_max), "mu_max must be finite and >= mu_init");
  require(settings.ratio_min_normal_N >= 0.0 && std::isfinite(settings.ratio_min_normal_N),
          "ratio_min_normal_N must be finite and >= 0");
  require(settings.G_init_N >= 0.0 && std::isfinite(settings.G_init_N), "G_init must be finite and >= 0");
  require(settings.mu_window >= 1 && settings.mu_window <= kMaxWindow, "mu_window must be in [1, 100000]");
  require(settings.G_window >= 1 && settings.G_window <= kMaxWindow, "G_window must be in [1, 100000]");
  require(settings.gravity_m_s2 > 0.0 && std::isfinite(settings.gravity_m_s2), "g must be finite and > 0");
  mu_ring_.values.resize(static_cast<size_t>(settings.mu_window));
  G_ring_.values.resize(static_cast<size_t>(settings.G_window));
  reset();
}

void GraspStateEstimator::reset() {
  // The windows start full of the initial values (Algorithm 1's Init: mu^0 = mu_init,
  // G^0 = G_init): a measurement moves mu and G by its share of the window only.
  std::fill(mu_ring_.values.begin(), mu_ring_.values.end(), settings_.mu_init);
  std::fill(G_ring_.values.begin(), G_ring_.values.end(), Eigen::Vector3d(0.0, 0.0, settings_.G_init_N));
  mu_ring_.next = G_ring_.next = 0;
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
      if (c.normal_N >= settings_.ratio_min_normal_N && c.normal_N > 0.0) {
        ratio = std::max(ratio, c.tangential_N.norm() / c.normal_N);
      }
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
  for (const double mu : mu_ring_.values) mu_max = std::max(mu_max, mu);
  Eigen::Vector3d G_sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& G : G_ring_.values) G_sum += G;
  mu_ = std::clamp(mu_max, settings_.mu_min, settings_.mu_max);
  G_W_ = G_sum / static_cast<double>(G_ring_.values.size());
}

}  // namespace griplab::policies
