#pragma once
// The contact force QP (policies/contact_force_qp.h) for Ipopt, an interior-point solver like
// the Clarabel solver TacDexGrasp used: a benchmark peer, never used at run time. Variables and
// rows as in tests/support/cgal_contact_qp.h; objective (1/2) x^T H x + c^T x of dense_qp
// (tests/support/random_qp_instance.h); exact constant Hessian.

#include "tests/support/random_qp_instance.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace griplab::test_support {

class IpoptContactQp final : public Ipopt::TNLP {
 public:
  explicit IpoptContactQp(const RandomQpInstance& q) : q_(q) {
    n_ = 3 * static_cast<int>(q.contacts.size());
    const DenseQp dense = dense_qp(q);
    H_ = dense.H;
    c_ = dense.c;
    x_ = Eigen::VectorXd::Zero(n_);
  }

  [[nodiscard]] const Eigen::VectorXd& x() const { return x_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = rows();
    nnz_jac_g = 3 * m;
    nnz_h_lag = n_ * (n_ + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    const double gamma = q_.settings.normal_max_N;
    for (Ipopt::Index v = 0; v < n; ++v) {
      const bool normal = v % 3 == 0;
      x_l[v] = normal ? std::min(q_.contacts[static_cast<size_t>(v / 3)].normal_min_N, gamma) : -1e19;
      x_u[v] = normal ? gamma : 1e19;
    }
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = -1e19;
      g_u[r] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    for (Ipopt::Index v = 0; v < n; ++v) {
      x[v] = v % 3 == 0 ? std::max(q_.contacts[static_cast<size_t>(v / 3)].normal_min_N, 1.0) : 0.0;
    }
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    f = 0.5 * v.dot(H_ * v) + c_.dot(v);
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) = H_ * Eigen::Map<const Eigen::VectorXd>(x, n) + c_;
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    for (Ipopt::Index r = 0; r < m; ++r) {
      const Eigen::Vector3d a = row(r);
      const int i = r / q_.settings.facets;
      g[r] = a.x() * x[3 * i] + a.y() * x[3 * i + 1] + a.z() * x[3 * i + 2];
    }
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    for (Ipopt::Index r = 0; r < m; ++r) {
      const int i = r / q_.settings.facets;
      for (int k = 0; k < 3; ++k) {
        if (values == nullptr) {
          iRow[3 * r + k] = r;
          jCol[3 * r + k] = 3 * i + k;
        } else {
          values[3 * r + k] = row(r)(k);
        }
      }
    }
    return true;
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override {
    int e = 0;
    for (int r = 0; r < n_; ++r) {
      for (int s = 0; s <= r; ++s, ++e) {
        if (values == nullptr) {
          iRow[e] = r;
          jCol[e] = s;
        } else {
          values[e] = obj_factor * H_(r, s);
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 private:
  [[nodiscard]] int rows() const { return static_cast<int>(q_.contacts.size()) * q_.settings.facets; }
  [[nodiscard]] Eigen::Vector3d row(int r) const {
    const int k = q_.settings.facets;
    const double theta = 2.0 * std::numbers::pi * (r % k) / k;
    return {-q_.mu * std::cos(std::numbers::pi / k), std::cos(theta), std::sin(theta)};
  }

  const RandomQpInstance& q_;
  int n_ = 0;
  Eigen::MatrixXd H_;
  Eigen::VectorXd c_;
  Eigen::VectorXd x_;
};

/// An Ipopt application set for these QPs: quiet, tolerance 1e-9, constant derivatives.
inline Ipopt::SmartPtr<Ipopt::IpoptApplication> quiet_ipopt() {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-9);
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Initialize();
  return app;
}

}  // namespace griplab::test_support
