// The contact force QP solver (policies/contact_force_qp.h) against CGAL's exact QP solver on
// 10^4 random instances (m = 2..5 contacts, 4..16 facets): the same forces to 1e-6 N.

#include "policies/contact_force_qp.h"

#include "tests/support/cgal_contact_qp.h"
#include "tests/support/random_qp_instance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace griplab::policies {
namespace {

constexpr double kAgreement_N = 1e-6;

// One shard per contact count, so ctest can run them side by side.
class AgainstCgal : public ::testing::TestWithParam<int> {};

TEST_P(AgainstCgal, SameForcesAsTheExactSolver) {
  const int m = GetParam();
  std::mt19937_64 rng(4000 + static_cast<unsigned>(m));
  double worst_N = 0.0;
  for (int n = 0; n < 2500; ++n) {
    const int facets = 4 + n % 13;
    const test_support::RandomQpInstance q = test_support::random_qp_instance(rng, m, facets);
    ContactForceQp qp(q.settings);
    const ContactForceQpSolution& ours = qp.solve(q.contacts, q.G_W, q.mu);
    const auto exact = test_support::solve_with_cgal(q);
    ASSERT_TRUE(exact.has_value()) << "instance " << n << ": CGAL found no optimum";
    for (int i = 0; i < m; ++i) {
      const double gap = (ours.force[static_cast<size_t>(i)].x_C - (*exact)[static_cast<size_t>(i)]).lpNorm<Eigen::Infinity>();
      worst_N = std::max(worst_N, gap);
      ASSERT_LE(gap, kAgreement_N) << "instance " << n << ", contact " << i;
    }
  }
  std::cout << "m = " << m << ": largest difference from CGAL over 2500 instances " << worst_N << " N\n";
}

INSTANTIATE_TEST_SUITE_P(Contacts, AgainstCgal, ::testing::Values(2, 3, 4, 5));

}  // namespace
}  // namespace griplab::policies
