// The contact force QP (policies/contact_force_qp.h, TacDexGrasp Eqs. 2-4): KKT conditions on
// 10^5 random instances, built here from the problem's own definition (objective and every
// constraint row), a closed-form two-finger hold, the tactile lower bound, the defined results
// of infeasible input, and the warm start.

#include "policies/contact_force_qp.h"

#include "tests/support/random_qp_instance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace griplab::policies {
namespace {

constexpr double kKkt = 1e-9;

struct KktResiduals {
  double primal = 0.0;         // max(C x - b, 0)
  double dual = 0.0;           // max(-lambda, 0)
  double complementarity = 0.0;  // max |lambda_j (C x - b)_j|
  double stationarity = 0.0;   // |H x + q + C^T lambda|_inf
};

// One constraint row a^T x_i <= b with its multiplier, in contact i's block.
struct Row {
  Eigen::Vector3d a;
  double b;
  double lambda;
};

std::vector<Row> rows_of(const FrictionPyramid& pyramid, double mu, double gamma, const QpContactForce& f) {
  std::vector<Row> rows;
  rows.push_back({Eigen::Vector3d(-1.0, 0.0, 0.0), -f.normal_min_N, f.lambda.w_lower});
  rows.push_back({Eigen::Vector3d(1.0, 0.0, 0.0), gamma, f.lambda.w_upper});
  for (int j = 0; j < pyramid.facets(); ++j) {
    double lambda = 0.0;
    if (j == f.lambda.facet) lambda += f.lambda.w_facet;
    if (j == f.lambda.edge_facet) lambda += f.lambda.w_edge;
    const Eigen::Vector2d& n = pyramid.facet_normal(j);
    rows.push_back({Eigen::Vector3d(-mu * std::cos(std::numbers::pi / pyramid.facets()), n.x(), n.y()), 0.0, lambda});
  }
  return rows;
}

// Objective ||A x - G||^2 + b1 sum |x - f|^2 + b2 sum |x|^2: its gradient is H x + q.
KktResiduals kkt(const test_support::RandomQpInstance& q, const ContactForceQpSolution& s,
                 const FrictionPyramid& pyramid) {
  KktResiduals r;
  Eigen::Vector3d net = -q.G_W;
  for (int i = 0; i < s.contacts; ++i) net += q.contacts[static_cast<size_t>(i)].R_WC * s.force[static_cast<size_t>(i)].x_C;
  for (int i = 0; i < s.contacts; ++i) {
    const QpContact& c = q.contacts[static_cast<size_t>(i)];
    const QpContactForce& f = s.force[static_cast<size_t>(i)];
    Eigen::Vector3d gradient = 2.0 * c.R_WC.transpose() * net +
                               2.0 * q.settings.beta_smooth * (f.x_C - c.f_previous_C) +
                               2.0 * q.settings.beta_penalty * f.x_C;
    for (const Row& row : rows_of(pyramid, q.mu, q.settings.normal_max_N, f)) {
      const double slack = row.a.dot(f.x_C) - row.b;
      r.primal = std::max(r.primal, slack);
      r.dual = std::max(r.dual, -row.lambda);
      r.complementarity = std::max(r.complementarity, std::abs(row.lambda * slack));
      gradient += row.lambda * row.a;
    }
    r.stationarity = std::max(r.stationarity, gradient.lpNorm<Eigen::Infinity>());
  }
  return r;
}

TEST(ContactForceQp, MeetsTheKktConditionsOnRandomInstances) {
  std::mt19937_64 rng(2026);
  int worst_iterations = 0;
  KktResiduals worst;
  for (int n = 0; n < 100000; ++n) {
    const int m = 2 + n % 4;
    const int facets = 4 + (n / 4) % 13;
    const test_support::RandomQpInstance q = test_support::random_qp_instance(rng, m, facets);
    ContactForceQp qp(q.settings);
    const ContactForceQpSolution& s = qp.solve(q.contacts, q.G_W, q.mu);
    ASSERT_NE(s.status, QpStatus::iteration_limit) << "instance " << n;
    const KktResiduals r = kkt(q, s, qp.pyramid());
    ASSERT_LE(r.primal, kKkt) << "instance " << n;
    ASSERT_LE(r.dual, kKkt) << "instance " << n;
    ASSERT_LE(r.complementarity, kKkt) << "instance " << n;
    ASSERT_LE(r.stationarity, kKkt) << "instance " << n;
    worst_iterations = std::max(worst_iterations, s.iterations);
    worst.stationarity = std::max(worst.stationarity, r.stationarity);
    worst.complementarity = std::max(worst.complementarity, r.complementarity);
  }
  std::cout << "worst of 1e5: " << worst_iterations << " Newton steps, stationarity " << worst.stationarity
            << ", complementarity " << worst.complementarity << "\n";
}

// Two fingers on opposite faces (normals +-x world) hold a weight W along +z. With beta1 = 0
// and 4 facets (facet 0 along the tangent z), each carries tau up at x_n = tau / a, a = mu
// cos(pi/4), and (2 tau - W)^2 + 2 beta2 tau^2 (1 + 1/a^2) is least at
// tau = W / (2 + beta2 (1 + 1/a^2)).
std::vector<QpContact> opposing_pair() {
  QpContact left, right;
  left.R_WC << 1, 0, 0,  //
      0, 0, -1,          //
      0, 1, 0;           // n = +x, d = +z, c = -y
  right.R_WC << -1, 0, 0,  //
      0, 0, 1,             //
      0, 1, 0;             // n = -x, d = +z, c = +y
  return {left, right};
}

TEST(ContactForceQp, TwoOpposingFingersCarryHalfTheWeightEach) {
  ContactForceQpSettings settings;
  settings.beta_smooth = 0.0;
  settings.beta_penalty = 0.01;
  settings.facets = 4;
  ContactForceQp qp(settings);
  const double W = 2.0, mu = 0.8, a = mu * std::cos(std::numbers::pi / 4.0);
  const double tau = W / (2.0 + settings.beta_penalty * (1.0 + 1.0 / (a * a)));
  const ContactForceQpSolution& s = qp.solve(opposing_pair(), {0.0, 0.0, W}, mu);
  EXPECT_EQ(s.status, QpStatus::solved);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(s.force[static_cast<size_t>(i)].x_C.x(), tau / a, 1e-12);
    EXPECT_NEAR(s.force[static_cast<size_t>(i)].x_C.y(), tau, 1e-12);
    EXPECT_NEAR(s.force[static_cast<size_t>(i)].x_C.z(), 0.0, 1e-12);
  }
  EXPECT_NEAR(s.net_W.z(), 2.0 * tau, 1e-12);
  EXPECT_NEAR(s.net_W.x(), 0.0, 1e-12) << "the squeeze cancels";
}

TEST(ContactForceQp, TheTactileLowerBoundRaisesTheNormalForce) {
  ContactForceQpSettings settings;
  settings.beta_smooth = 0.0;
  settings.facets = 4;
  ContactForceQp qp(settings);
  std::vector<QpContact> pair = opposing_pair();
  pair[0].normal_min_N = 6.0;  // Eq. 4: the measured tangential force asks for more
  const ContactForceQpSolution& s = qp.solve(pair, {0.0, 0.0, 2.0}, 0.8);
  EXPECT_EQ(s.status, QpStatus::solved);
  EXPECT_NEAR(s.force[0].x_C.x(), 6.0, 1e-12);
  // The other finger balances the squeeze less its penalty: (6 - x)^2 + beta2 x^2 is least at
  // x = 6 / (1 + beta2).
  EXPECT_NEAR(s.force[1].x_C.x(), 6.0 / (1.0 + settings.beta_penalty), 1e-12);
  EXPECT_GT(s.force[0].lambda.w_lower, 0.0) << "the bound is active";
}

TEST(ContactForceQp, ALowerBoundAboveGammaPinsTheForceAtGamma) {
  ContactForceQpSettings settings;
  settings.normal_max_N = 5.0;
  ContactForceQp qp(settings);
  std::vector<QpContact> pair = opposing_pair();
  pair[1].normal_min_N = 7.0;
  const ContactForceQpSolution& s = qp.solve(pair, {0.0, 0.0, 1.0}, 0.8);
  EXPECT_EQ(s.status, QpStatus::lower_bound_above_limit);
  EXPECT_NEAR(s.force[1].x_C.x(), 5.0, 1e-12);
  EXPECT_EQ(s.force[1].normal_min_N, 5.0);
}

TEST(ContactForceQp, NoBalancePossibleIsUnbalancedWithItsResidual) {
  ContactForceQp qp(ContactForceQpSettings{});
  std::vector<QpContact> same_side = opposing_pair();
  same_side[1] = same_side[0];  // both push along +x; G asks for a pull along -x
  const ContactForceQpSolution& s = qp.solve(same_side, {-1.0, 0.0, 0.0}, 0.8);
  EXPECT_EQ(s.status, QpStatus::unbalanced);
  EXPECT_NEAR(s.balance_residual_N, 1.0, 1e-9) << "pushing cannot pull: zero force is best";
  EXPECT_EQ(qp.solve({}, {0.0, 0.0, 1.0}, 0.8).status, QpStatus::unbalanced);
  EXPECT_EQ(qp.solve({}, Eigen::Vector3d::Zero(), 0.8).status, QpStatus::solved);
}

TEST(ContactForceQp, WarmStartRepeatsTheAnswerAtOnce) {
  std::mt19937_64 rng(3);
  const test_support::RandomQpInstance q = test_support::random_qp_instance(rng, 4, 8);
  ContactForceQp qp(q.settings);
  const ContactForceQpSolution first = qp.solve(q.contacts, q.G_W, q.mu);
  const ContactForceQpSolution& again = qp.solve(q.contacts, q.G_W, q.mu);
  EXPECT_EQ(again.iterations, 0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((again.force[static_cast<size_t>(i)].x_C - first.force[static_cast<size_t>(i)].x_C).norm(), 1e-12);
  }
  qp.reset();
  EXPECT_GT(qp.solve(q.contacts, q.G_W, q.mu).iterations, 0) << "reset forgets the warm start";
}

TEST(ContactForceQp, RefusesBadSettingsAndInput) {
  ContactForceQpSettings no_beta;
  no_beta.beta_smooth = no_beta.beta_penalty = 0.0;
  EXPECT_THROW(ContactForceQp{no_beta}, std::invalid_argument);
  ContactForceQpSettings no_gamma;
  no_gamma.normal_max_N = 0.0;
  EXPECT_THROW(ContactForceQp{no_gamma}, std::invalid_argument);
  ContactForceQp qp(ContactForceQpSettings{});
  EXPECT_THROW(qp.solve(opposing_pair(), {0.0, 0.0, 1.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(qp.solve(std::vector<QpContact>(9), {0.0, 0.0, 1.0}, 0.8), std::invalid_argument);
  std::vector<QpContact> nan_bound = opposing_pair();
  nan_bound[0].normal_min_N = std::nan("");
  EXPECT_THROW(qp.solve(nan_bound, {0.0, 0.0, 1.0}, 0.8), std::invalid_argument);
}

}  // namespace
}  // namespace griplab::policies
