#pragma once
// The contact force QP (policies/contact_force_qp.h) written out for CGAL's exact QP solver, a
// test oracle and a benchmark peer, never used at run time. CGAL minimises x^T D x + c^T x
// subject to A x <= b and variable bounds, taking 2D entry by entry: 2D = H and c of
// dense_qp (tests/support/random_qp_instance.h); variables (x_i,n, x_i,d, x_i,c) per contact, x_i,n in [lower_i, gamma], facet rows
// -mu cos(pi/k) x_n + cos(theta_j) x_d + sin(theta_j) x_c <= 0. Input doubles convert exactly to
// the exact number type (Gmpzf), so the answer is the true optimum of the double-valued problem.

#include "tests/support/random_qp_instance.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace griplab::test_support {

using CgalProgram = CGAL::Quadratic_program<double>;

inline CgalProgram cgal_program(const RandomQpInstance& q) {
  const int m = static_cast<int>(q.contacts.size());
  const int n = 3 * m;
  const auto [H, c] = dense_qp(q);
  CgalProgram program(CGAL::SMALLER, false, 0.0, false, 0.0);
  for (int r = 0; r < n; ++r) {
    for (int s = 0; s <= r; ++s) program.set_d(r, s, H(r, s));
    program.set_c(r, c(r));
  }
  const int k = q.settings.facets;
  const double inradius = q.mu * std::cos(std::numbers::pi / k);
  int row = 0;
  for (int i = 0; i < m; ++i) {
    const double gamma = q.settings.normal_max_N;
    program.set_l(3 * i, true, std::min(q.contacts[static_cast<size_t>(i)].normal_min_N, gamma));
    program.set_u(3 * i, true, gamma);
    for (int j = 0; j < k; ++j, ++row) {
      const double theta = 2.0 * std::numbers::pi * j / k;
      program.set_a(3 * i, row, -inradius);
      program.set_a(3 * i + 1, row, std::cos(theta));
      program.set_a(3 * i + 2, row, std::sin(theta));
      program.set_b(row, 0.0);
    }
  }
  return program;
}

/// CGAL's exact optimum, per contact in its frame; nullopt if CGAL reports no optimum.
inline std::optional<std::vector<Eigen::Vector3d>> solve_with_cgal(const RandomQpInstance& q) {
  const CgalProgram program = cgal_program(q);
  const CGAL::Quadratic_program_solution<CGAL::Gmpzf> solution =
      CGAL::solve_quadratic_program(program, CGAL::Gmpzf());
  if (!solution.is_optimal()) return std::nullopt;
  std::vector<Eigen::Vector3d> x(q.contacts.size());
  int v = 0;
  for (auto it = solution.variable_values_begin(); it != solution.variable_values_end(); ++it, ++v) {
    x[static_cast<size_t>(v / 3)](v % 3) = CGAL::to_double(*it);
  }
  return x;
}

}  // namespace griplab::test_support
