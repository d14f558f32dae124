#pragma once
// Random instances of the contact force QP (policies/contact_force_qp.h), one generator for the
// KKT test, the exact-solver oracle test and the solver benchmark, so they see the same problems.
// Ranges: m contacts with uniformly random frames, mu in [0.2, 1.5], G of 0.1-5 N in a random
// direction, previous forces inside the cone, lower bounds 0 (a third of the contacts) or up to
// 60 % of gamma, beta1 in [0, 1], beta2 in [1e-3, 0.1], gamma 10 N.

#include "policies/contact_force_qp.h"

#include <Eigen/Geometry>

#include <random>
#include <vector>

namespace griplab::test_support {

struct RandomQpInstance {
  policies::ContactForceQpSettings settings;
  std::vector<policies::QpContact> contacts;
  Eigen::Vector3d G_W;
  double mu = 1.0;
};

inline Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

inline RandomQpInstance random_qp_instance(std::mt19937_64& rng, int contacts, int facets) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  RandomQpInstance q;
  q.settings.facets = facets;
  q.settings.normal_max_N = 10.0;
  q.settings.beta_smooth = unit(rng);
  q.settings.beta_penalty = 1e-3 + 0.099 * unit(rng);
  q.mu = 0.2 + 1.3 * unit(rng);
  const Eigen::Vector3d direction(normal(rng), normal(rng), normal(rng));
  q.G_W = (0.1 + 4.9 * unit(rng)) * direction.normalized();
  for (int i = 0; i < contacts; ++i) {
    policies::QpContact c;
    c.R_WC = random_rotation(rng);
    const double fn = 5.0 * unit(rng);
    const double ft = q.mu * fn * unit(rng) * 0.7;
    const double angle = 6.283185307179586 * unit(rng);
    c.f_previous_C = Eigen::Vector3d(fn, ft * std::cos(angle), ft * std::sin(angle));
    c.normal_min_N = unit(rng) < 1.0 / 3.0 ? 0.0 : 0.6 * q.settings.normal_max_N * unit(rng);
    q.contacts.push_back(c);
  }
  return q;
}

/// The instance as a dense QP in the stacked variables (x_1, .., x_m), each in its contact's
/// frame: minimise (1/2) x^T H x + c^T x, the objective of Eq. 2 less its constant, with
/// H = 2 (A_W^T A_W + (beta1 + beta2) I), c = -2 (A_W^T G + beta1 f^prev), A_W = [R_1 .. R_m].
struct DenseQp {
  Eigen::MatrixXd H;
  Eigen::VectorXd c;
};

inline DenseQp dense_qp(const RandomQpInstance& q) {
  const int m = static_cast<int>(q.contacts.size());
  const int n = 3 * m;
  Eigen::MatrixXd A_W(3, n);
  Eigen::VectorXd f_previous(n);
  for (int i = 0; i < m; ++i) {
    A_W.block<3, 3>(0, 3 * i) = q.contacts[static_cast<size_t>(i)].R_WC;
    f_previous.segment<3>(3 * i) = q.contacts[static_cast<size_t>(i)].f_previous_C;
  }
  const double beta = q.settings.beta_smooth + q.settings.beta_penalty;
  return {2.0 * (A_W.transpose() * A_W + beta * Eigen::MatrixXd::Identity(n, n)),
          -2.0 * (A_W.transpose() * q.G_W + q.settings.beta_smooth * f_previous)};
}

}  // namespace griplab::test_support
