#include "policies/contact_force_qp.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace griplab::policies {
namespace {

constexpr double kArmijoFraction = 1e-4;   // of the dual's first-order increase
constexpr int kMaxHalvings = 40;
constexpr double kResidualTolerance = 1e-13;  // |F|_inf, relative to the problem's force scale
constexpr double kBalanceFloor_N = 1e-3;
constexpr double kNearResidual = 1e-6;  // |F|_inf, relative: below it the residual must halve

[[noreturn]] void refuse(const std::string& what) {
  throw std::invalid_argument("ContactForceQp: " + what);
}

// The message is built only on failure: solve() checks its input at every call.
#define GRIPLAB_QP_REQUIRE(ok, what) \
  do {                               \
    if (!(ok)) refuse(what);         \
  } while (false)

}  // namespace

struct ContactForceQp::DualPoint {
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  Eigen::Vector3d F = Eigen::Vector3d::Zero();             // u - (A x(u) - G)
  double dual = 0.0;                                        // D(u), concave, grad = -2 F
  std::array<PyramidProjection, kMaxQpContacts> projection{};
};

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::solved: return "solved";
    case QpStatus::lower_bound_above_limit: return "lower_bound_above_limit";
    case QpStatus::unbalanced: return "unbalanced";
    case QpStatus::iteration_limit: return "iteration_limit";
  }
  return "unknown";
}

ContactForceQp::ContactForceQp(const ContactForceQpSettings& settings)
    : settings_(settings), pyramid_(settings.facets), beta_(settings.beta_smooth + settings.beta_penalty) {
  GRIPLAB_QP_REQUIRE(settings.beta_smooth >= 0.0, "beta_smooth = " + std::to_string(settings.beta_smooth) + " is negative");
  GRIPLAB_QP_REQUIRE(settings.beta_penalty >= 0.0, "beta_penalty = " + std::to_string(settings.beta_penalty) + " is negative");
  GRIPLAB_QP_REQUIRE(beta_ > 0.0, "beta_smooth + beta_penalty must be > 0 (the QP is then strictly convex)");
  GRIPLAB_QP_REQUIRE(settings.normal_max_N > 0.0, "normal_max_N = " + std::to_string(settings.normal_max_N) + " must be > 0");
  GRIPLAB_QP_REQUIRE(settings.max_iterations >= 1, "max_iterations must be >= 1");
  GRIPLAB_QP_REQUIRE(settings.balance_tolerance >= 0.0, "balance_tolerance must be >= 0");
}

void ContactForceQp::reset() {
  warm_ = false;
  u_warm_.setZero();
}

void ContactForceQp::evaluate(std::span<const QpContact> contacts, const Eigen::Vector3d& G_W, double mu,
                              const Eigen::Vector3d& u, DualPoint& point) const {
  point.u = u;
  Eigen::Vector3d net_W = Eigen::Vector3d::Zero();
  double dual = -u.squaredNorm() - 2.0 * u.dot(G_W);
  for (size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::Matrix3d& R = contacts[i].R_WC;
    const Eigen::Vector3d p_C = center_C_[i] - R.transpose() * u / beta_;
    PyramidProjection& proj = point.projection[i];
    proj = pyramid_.project(p_C, mu, lower_N_[i], settings_.normal_max_N);
    const Eigen::Vector3d f_W = R * proj.x_C;
    net_W += f_W;
    dual += 2.0 * u.dot(f_W) + beta_ * (proj.x_C - center_C_[i]).squaredNorm();
  }
  point.F = u - (net_W - G_W);
  point.dual = dual;
}

ContactForceQp::Prepared ContactForceQp::prepare(std::span<const QpContact> contacts,
                                                 const Eigen::Vector3d& G_W, double mu) {
  GRIPLAB_QP_REQUIRE(contacts.size() <= static_cast<size_t>(kMaxQpContacts),
          std::to_string(contacts.size()) + " contacts, at most " + std::to_string(kMaxQpContacts));
  GRIPLAB_QP_REQUIRE(mu > 0.0 && std::isfinite(mu), "mu = " + std::to_string(mu) + " must be finite and > 0");
  GRIPLAB_QP_REQUIRE(G_W.allFinite(), "G is not finite");
  Prepared prepared{1.0 + G_W.norm(), false, Eigen::Vector3d::Zero()};
  Eigen::Vector3d unconstrained = -G_W;  // sum_i R_i c_i - G
  for (size_t i = 0; i < contacts.size(); ++i) {
    const double lower = contacts[i].normal_min_N;
    GRIPLAB_QP_REQUIRE(lower >= 0.0 && std::isfinite(lower), "contact " + std::to_string(i) +
                                                      ": normal_min_N = " + std::to_string(lower));
    GRIPLAB_QP_REQUIRE(contacts[i].R_WC.allFinite() && contacts[i].f_previous_C.allFinite(),
            "contact " + std::to_string(i) + " is not finite");
    prepared.bound_lowered = prepared.bound_lowered || lower > settings_.normal_max_N;
    lower_N_[i] = std::min(lower, settings_.normal_max_N);
    center_C_[i] = settings_.beta_smooth / beta_ * contacts[i].f_previous_C;
    unconstrained += contacts[i].R_WC * center_C_[i];
    prepared.force_scale_N += center_C_[i].norm() + lower_N_[i];
  }
  // Cold start: the unconstrained optimum's residual, u = (sum R_i c_i - G) beta / (beta + m).
  const double m = static_cast<double>(contacts.size());
  prepared.u_start = warm_ ? u_warm_ : Eigen::Vector3d(unconstrained * beta_ / (beta_ + m));
  return prepared;
}

Eigen::Matrix3d ContactForceQp::residual_derivative(std::span<const QpContact> contacts,
                                                    const DualPoint& point) const {
  // dF/du = I + (1/beta) sum_i R_i P_i R_i^T, each P_i one axis projector turned into world axes.
  Eigen::Matrix3d dF_du = Eigen::Matrix3d::Identity();
  for (size_t i = 0; i < contacts.size(); ++i) {
    const AxisProjector& P = point.projection[i].dx_dp;
    const Eigen::Vector3d a_W = contacts[i].R_WC * P.axis;
    switch (P.kind) {
      case AxisProjector::Kind::identity: dF_du.diagonal().array() += 1.0 / beta_; break;
      case AxisProjector::Kind::remove_axis:
        dF_du.diagonal().array() += 1.0 / beta_;
        dF_du.noalias() -= a_W * a_W.transpose() / beta_;
        break;
      case AxisProjector::Kind::keep_axis: dF_du.noalias() += a_W * a_W.transpose() / beta_; break;
      case AxisProjector::Kind::zero: break;
    }
  }
  return dF_du;
}

bool ContactForceQp::newton(std::span<const QpContact> contacts, const Eigen::Vector3d& G_W, double mu,
                            double tolerance, DualPoint*& point, DualPoint*& trial) {
  int iterations = 0;
  for (; iterations < settings_.max_iterations && point->F.lpNorm<Eigen::Infinity>() > tolerance; ++iterations) {
    const Eigen::Vector3d step = residual_derivative(contacts, *point).llt().solve(-point->F);
    const double slope = -2.0 * point->F.dot(step);  // dD/dt at t = 0 (> 0: dF_du is SPD)
    // Far from the optimum: Armijo on the dual, which then rises at every step. Near it, the
    // dual's change (~|F|^2) drowns in rounding: there a step must halve the residual instead.
    const bool near = point->F.lpNorm<Eigen::Infinity>() <= kNearResidual * tolerance / kResidualTolerance;
    double t = 1.0;
    bool accepted = false;
    for (int h = 0; h < kMaxHalvings && !accepted; ++h, t *= 0.5) {
      evaluate(contacts, G_W, mu, point->u + t * step, *trial);
      accepted = near ? trial->F.squaredNorm() <= 0.25 * point->F.squaredNorm()
                      : trial->dual >= point->dual + kArmijoFraction * t * slope;
    }
    if (!accepted) break;
    std::swap(point, trial);
  }
  solution_.iterations = iterations;
  return point->F.lpNorm<Eigen::Infinity>() <= tolerance;
}

void ContactForceQp::finish(std::span<const QpContact> contacts, const Eigen::Vector3d& G_W,
                            const DualPoint& point, bool converged, bool bound_lowered) {
  solution_.contacts = static_cast<int>(contacts.size());
  Eigen::Vector3d net_W = Eigen::Vector3d::Zero();
  double objective = 0.0;
  for (size_t i = 0; i < contacts.size(); ++i) {
    QpContactForce& out = solution_.force[i];
    const PyramidProjection& proj = point.projection[i];
    out.x_C = proj.x_C;
    out.f_W = contacts[i].R_WC * proj.x_C;
    out.normal_min_N = lower_N_[i];
    out.lambda = proj.active;
    for (double* w : {&out.lambda.w_lower, &out.lambda.w_upper, &out.lambda.w_facet, &out.lambda.w_edge}) {
      *w *= 2.0 * beta_;
    }
    net_W += out.f_W;
    objective += settings_.beta_smooth * (proj.x_C - contacts[i].f_previous_C).squaredNorm() +
                 settings_.beta_penalty * proj.x_C.squaredNorm();
  }
  solution_.net_W = net_W;
  solution_.balance_residual_N = (net_W - G_W).norm();
  solution_.objective = objective + (net_W - G_W).squaredNorm();
  const bool balanced =
      solution_.balance_residual_N <= settings_.balance_tolerance * G_W.norm() + kBalanceFloor_N;
  solution_.status = !converged      ? QpStatus::iteration_limit
                     : bound_lowered ? QpStatus::lower_bound_above_limit
                     : !balanced     ? QpStatus::unbalanced
                                     : QpStatus::solved;
}

const ContactForceQpSolution& ContactForceQp::solve(std::span<const QpContact> contacts,
                                                    const Eigen::Vector3d& G_W, double mu) {
  const Prepared prepared = prepare(contacts, G_W, mu);
  DualPoint first, second;
  DualPoint* point = &first;
  DualPoint* trial = &second;
  evaluate(contacts, G_W, mu, prepared.u_start, *point);
  const bool converged = newton(contacts, G_W, mu, kResidualTolerance * prepared.force_scale_N, point, trial);
  u_warm_ = point->u;
  warm_ = true;
  finish(contacts, G_W, *point, converged, prepared.bound_lowered);
  return solution_;
}

}  // namespace griplab::policies
