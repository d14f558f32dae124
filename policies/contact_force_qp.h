#pragma once
// The contact force distribution QP of TacDexGrasp (Eqs. 2-4, `../shared/papers/tacdexgrasp.txt`):
//
//   min over x_1..x_m   || sum_i R_i x_i - G ||^2 + beta1 sum_i ||x_i - f_i^prev||^2
//                                                 + beta2 sum_i ||x_i||^2
//   s.t.  x_i in the truncated friction pyramid of contact i (policies/friction_pyramid.h):
//         lower_i <= x_i,n <= gamma, facets(mu).
//
// x_i = (normal, d, c) is contact i's force in its frame C_i; R_i = J_i^T = [n_i d_i c_i] turns it
// into world axes (n_i the inward normal, n_i = d_i x c_i). G is the force the contacts must exert
// ON THE OBJECT (the weight's opposite, plus m a when the object accelerates). lower_i is Eq. 4's
// tactile bound |f^r_i,t| / mu (or 0 without it). All forces in newtons.
//
// Solver: the dual in the net-force residual u = sum_i R_i x_i - G, a 3-vector. Writing
// beta = beta1 + beta2 and c_i = beta1 f_i^prev / beta, the objective is, up to a constant,
// max_u min_x 2 u^T (A x - G) - |u|^2 + beta sum |x_i - c_i|^2; the inner minimum is separable:
//
//   x_i(u) = Proj_i(c_i - R_i^T u / beta)       (an exact closed-form projection),
//
// and the optimum solves F(u) = u - (sum_i R_i x_i(u) - G) = 0: three equations, piecewise
// affine, with derivative I + (1/beta) sum_i R_i P_i R_i^T >= I (P_i the projection's derivative).
// Semismooth Newton on F, globalized by a backtracking line search on the concave dual, reaches
// the exact piece in a few steps and is then exact to rounding. This is the closed form the
// structure offers (the Hessian 2(A^T A + beta I) with A A^T = m I inverts by Woodbury): no
// factorization beyond a 3 x 3 per step, no allocation. Warm start: the previous solve's u.
//
// Multipliers: lambda_i = 2 beta (p_i - x_i) decomposed on the active constraints (the
// projection's normal-cone weights, times 2 beta), so that the primal KKT conditions
// H x + q + C^T lambda = 0, lambda >= 0, lambda^T (C x - b) = 0 can be checked from outside.
//
// Defined results for infeasible input:
//  - a lower bound above gamma: that contact's bound is lowered to gamma (the force is pinned at
//    gamma) and the status is lower_bound_above_limit;
//  - no force balance possible (e.g. all normals on one side of G): the QP is still solved (its
//    constraints are feasible), and the status is unbalanced when the balance residual
//    |sum f - G| exceeds balance_tolerance |G| (+ 1 mN).
//  - no contacts: all zero, status unbalanced unless G = 0.

#include "policies/friction_pyramid.h"

#include <Eigen/Core>

#include <array>
#include <span>

namespace griplab::policies {

inline constexpr int kMaxQpContacts = 8;

struct ContactForceQpSettings {
  double beta_smooth = 0.1;    ///< beta1: weight of |x_i - f_i^prev|^2 [-]
  double beta_penalty = 0.01;  ///< beta2: weight of |x_i|^2 [-]
  double normal_max_N = 10.0;  ///< gamma: upper bound on each normal force [N]
  int facets = 8;              ///< facets of each friction pyramid
  int max_iterations = 50;     ///< Newton steps before the status iteration_limit
  double balance_tolerance = 0.05;  ///< |sum f - G| above this times |G| (+ 1 mN): unbalanced [-]
};

struct QpContact {
  Eigen::Matrix3d R_WC = Eigen::Matrix3d::Identity();  ///< columns n, d, c in world axes
  Eigen::Vector3d f_previous_C = Eigen::Vector3d::Zero();  ///< f_i^{t-1}, contact frame [N]
  double normal_min_N = 0.0;  ///< Eq. 4's lower bound on the normal force [N]
};

enum class QpStatus { solved, lower_bound_above_limit, unbalanced, iteration_limit };

[[nodiscard]] const char* to_string(QpStatus status);

struct QpContactForce {
  Eigen::Vector3d x_C = Eigen::Vector3d::Zero();  ///< (normal, d, c) [N]
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< R_WC x_C: on the object, world axes [N]
  double normal_min_N = 0.0;   ///< the lower bound used (after lowering to gamma)
  PyramidActiveSet lambda;     ///< the KKT multipliers of the constraints that hold x [N]
};

struct ContactForceQpSolution {
  QpStatus status = QpStatus::solved;
  int contacts = 0;
  int iterations = 0;
  std::array<QpContactForce, kMaxQpContacts> force{};
  Eigen::Vector3d net_W = Eigen::Vector3d::Zero();  ///< sum_i f_W [N]
  double balance_residual_N = 0.0;                  ///< |net - G|
  double objective = 0.0;                           ///< Eq. 2's value [N^2]
};

class ContactForceQp final {
 public:
  /// Throws std::invalid_argument naming the setting: beta1, beta2 >= 0 with beta1 + beta2 > 0,
  /// gamma > 0, facets in [3, 64], max_iterations >= 1, balance_tolerance >= 0.
  explicit ContactForceQp(const ContactForceQpSettings& settings);

  /// Solves for 0..kMaxQpContacts contacts with friction coefficient mu > 0 (throws
  /// std::invalid_argument on more contacts, mu <= 0, or a negative or NaN bound).
  const ContactForceQpSolution& solve(std::span<const QpContact> contacts, const Eigen::Vector3d& G_W,
                                      double mu);

  /// Forgets the warm start: the next solve starts from the unconstrained optimum.
  void reset();

  [[nodiscard]] const ContactForceQpSettings& settings() const { return settings_; }
  [[nodiscard]] const FrictionPyramid& pyramid() const { return pyramid_; }

 private:
  struct DualPoint;
  void evaluate(std::span<const QpContact> contacts, const Eigen::Vector3d& G_W, double mu,
                const Eigen::Vector3d& u, DualPoint& point) const;
  struct Prepared {
    double force_scale_N;
    bool bound_lowered;
    Eigen::Vector3d u_start;
  };
  Prepared prepare(std::span<const QpContact> contacts, const Eigen::Vector3d& G_W, double mu);
  [[nodiscard]] Eigen::Matrix3d residual_derivative(std::span<const QpContact> contacts,
                                                    const DualPoint& point) const;
  /// Semismooth Newton from `point`; returns whether |F| reached the tolerance.
  bool newton(std::span<const QpContact> contacts, const Eigen::Vector3d& G_W, double mu,
              double tolerance, DualPoint*& point, DualPoint*& trial);
  void finish(std::span<const QpContact> contacts, const Eigen::Vector3d& G_W, const DualPoint& point,
              bool converged, bool bound_lowered);

  ContactForceQpSettings settings_;
  FrictionPyramid pyramid_;
  double beta_;
  std::array<Eigen::Vector3d, kMaxQpContacts> center_C_{};  // c_i = beta1 f_i^prev / beta
  std::array<double, kMaxQpContacts> lower_N_{};
  Eigen::Vector3d u_warm_ = Eigen::Vector3d::Zero();
  bool warm_ = false;
  ContactForceQpSolution solution_;
};

}  // namespace griplab::policies
