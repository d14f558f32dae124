// The friction pyramid (policies/friction_pyramid.h): inscribed in the Coulomb cone, and its
// projection is the nearest point, checked from outside: the projected point is in the set and
// (p - x) . (v - x) <= 0 for every vertex v of the (bounded, convex) set; the normal-cone weights
// rebuild p - x; the derivative matches central differences away from the pieces' borders.

#include "policies/friction_pyramid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace griplab::policies {
namespace {

constexpr double kTight = 1e-12;

// The vertices of {lower <= x_n <= upper, facets(mu)}: the two sections' polygon corners.
std::vector<Eigen::Vector3d> vertices(int facets, double mu, double lower, double upper) {
  std::vector<Eigen::Vector3d> out;
  for (const double xn : {lower, upper}) {
    for (int j = 0; j < facets; ++j) {
      const double angle = (2.0 * j + 1.0) * std::numbers::pi / facets;
      out.emplace_back(xn, mu * xn * std::cos(angle), mu * xn * std::sin(angle));
    }
  }
  return out;
}

double worst_violation(const FrictionPyramid& pyramid, const Eigen::Vector3d& x, double mu, double lower,
                       double upper) {
  double worst = std::max(lower - x.x(), x.x() - upper);
  for (int j = 0; j < pyramid.facets(); ++j) {
    worst = std::max(worst, pyramid.facet_normal(j).dot(x.tail<2>()) - pyramid.inradius(mu) * x.x());
  }
  return worst;
}

Eigen::Vector3d outward_normal(const FrictionPyramid& pyramid, int j, double mu) {
  return {-pyramid.inradius(mu), pyramid.facet_normal(j).x(), pyramid.facet_normal(j).y()};
}

TEST(FrictionPyramid, IsInscribedInTheCoulombCone) {
  for (const int k : {3, 4, 8, 16}) {
    const FrictionPyramid pyramid(k);
    for (const Eigen::Vector3d& v : vertices(k, 0.7, 0.0, 2.0)) {
      EXPECT_NEAR(v.tail<2>().norm(), 0.7 * v.x(), kTight) << "a vertex is on the true cone";
      EXPECT_LE(worst_violation(pyramid, v, 0.7, 0.0, 2.0), kTight) << "and in the pyramid";
    }
    // The facet's middle is mu cos(pi/k) out: the pyramid is strictly inside between edges.
    EXPECT_NEAR(pyramid.inradius(0.7), 0.7 * std::cos(std::numbers::pi / k), kTight);
  }
}

TEST(FrictionPyramid, ProjectionIsTheNearestPoint) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 2.0);
  for (int trial = 0; trial < 20000; ++trial) {
    const int k = 3 + trial % 14;
    const FrictionPyramid pyramid(k);
    const double mu = 0.2 + 1.3 * unit(rng);
    const double lower = trial % 3 == 0 ? 0.0 : 2.0 * unit(rng);
    const double upper = lower + 3.0 * unit(rng);
    const Eigen::Vector3d p(normal(rng), normal(rng), normal(rng));
    const PyramidProjection proj = pyramid.project(p, mu, lower, upper);
    const Eigen::Vector3d& x = proj.x_C;
    ASSERT_LE(worst_violation(pyramid, x, mu, lower, upper), kTight) << "trial " << trial;
    for (const Eigen::Vector3d& v : vertices(k, mu, lower, upper)) {
      ASSERT_LE((p - x).dot(v - x), 1e-10) << "trial " << trial << ": a vertex is nearer";
    }
    // The weights are >= 0 and rebuild p - x from the active constraints' outward normals.
    const PyramidActiveSet& a = proj.active;
    Eigen::Vector3d rebuilt(a.w_upper - a.w_lower, 0.0, 0.0);
    if (a.facet >= 0) rebuilt += a.w_facet * outward_normal(pyramid, a.facet, mu);
    if (a.edge_facet >= 0) rebuilt += a.w_edge * outward_normal(pyramid, a.edge_facet, mu);
    ASSERT_LT((rebuilt - (p - x)).norm(), 1e-11) << "trial " << trial;
    for (const double w : {a.w_lower, a.w_upper, a.w_facet, a.w_edge}) ASSERT_GE(w, -1e-12) << trial;
  }
}

TEST(FrictionPyramid, DerivativeMatchesCentralDifferences) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 2.0);
  const FrictionPyramid pyramid(6);
  const double mu = 0.8, lower = 0.5, upper = 3.0, h = 1e-6;
  int compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d p(normal(rng), normal(rng), normal(rng));
    const PyramidProjection proj = pyramid.project(p, mu, lower, upper);
    Eigen::Matrix3d numeric;
    bool same_piece = true;
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d dp = h * Eigen::Vector3d::Unit(c);
      const PyramidProjection plus = pyramid.project(p + dp, mu, lower, upper);
      const PyramidProjection minus = pyramid.project(p - dp, mu, lower, upper);
      same_piece = same_piece && (plus.dx_dp.matrix() - proj.dx_dp.matrix()).norm() < kTight &&
                   (minus.dx_dp.matrix() - proj.dx_dp.matrix()).norm() < kTight;
      numeric.col(c) = (plus.x_C - minus.x_C) / (2.0 * h);
    }
    if (!same_piece) continue;  // a border between pieces lies within h
    ++compared;
    ASSERT_LT((numeric - proj.dx_dp.matrix()).norm(), 1e-8) << "trial " << trial;
  }
  EXPECT_GT(compared, 1900);
}

TEST(FrictionPyramid, ClosedFormCases) {
  const FrictionPyramid pyramid(4);
  const double mu = 1.0, a = std::cos(std::numbers::pi / 4.0);
  // Inside: unchanged.
  EXPECT_LT((pyramid.project({1.0, 0.2, 0.1}, mu, 0.0, 5.0).x_C - Eigen::Vector3d(1.0, 0.2, 0.1)).norm(), kTight);
  // Beyond facet 0 in its middle: onto the plane x_d = a x_n.
  const Eigen::Vector3d p(1.0, 2.0, 0.0);
  const double excess = (2.0 - a) / (1.0 + a * a);
  const Eigen::Vector3d x = pyramid.project(p, mu, 0.0, 5.0).x_C;
  EXPECT_LT((x - Eigen::Vector3d(1.0 + a * excess, 2.0 - excess, 0.0)).norm(), kTight);
  // Pulling (x_n < 0, no tangential): the apex when lower = 0, the lower section's centre otherwise.
  EXPECT_LT(pyramid.project({-1.0, 0.0, 0.0}, mu, 0.0, 5.0).x_C.norm(), kTight);
  EXPECT_LT((pyramid.project({-1.0, 0.0, 0.0}, mu, 0.5, 5.0).x_C - Eigen::Vector3d(0.5, 0.0, 0.0)).norm(), kTight);
  // Above gamma with a small tangential: clamped to gamma.
  EXPECT_LT((pyramid.project({9.0, 0.3, 0.0}, mu, 0.0, 5.0).x_C - Eigen::Vector3d(5.0, 0.3, 0.0)).norm(), kTight);
}

TEST(FrictionPyramid, RefusesFacetCountsOutsideItsRange) {
  EXPECT_THROW(FrictionPyramid(2), std::invalid_argument);
  EXPECT_THROW(FrictionPyramid(65), std::invalid_argument);
}

}  // namespace
}  // namespace griplab::policies
