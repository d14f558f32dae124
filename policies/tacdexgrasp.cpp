#include "policies/tacdexgrasp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace griplab::policies {
namespace {

bool is_integer(double v) { return std::floor(v) == v; }

TacDexGraspParams validated(const TacDexGraspParams& params) {
  detail::throw_if_invalid(TacDexGrasp::kName, params.validate());
  return params;
}

GraspStateEstimatorSettings estimator_settings(const TacDexGraspParams& p) {
  GraspStateEstimatorSettings s;
  s.mu_init = p.mu_init;
  s.mu_min = p.mu_min;
  s.mu_max = p.mu_max;
  s.ratio_min_normal_N = p.ratio_min_normal_N;
  s.G_init_N = p.G_init_N;
  s.mu_window = static_cast<int>(p.mu_window);
  s.G_window = static_cast<int>(p.G_window);
  return s;
}

ContactForceQpSettings qp_settings(const TacDexGraspParams& p) {
  ContactForceQpSettings s;
  s.beta_smooth = p.beta_smooth;
  s.beta_penalty = p.beta_penalty;
  s.normal_max_N = p.normal_max_N;
  s.facets = static_cast<int>(p.facets);
  return s;
}

}  // namespace

Eigen::Matrix3d contact_frame_W(const TactileObservation& t) {
  const Eigen::Matrix3d& R_WT = t.T_W_T.linear();
  const Eigen::Vector3d n_W = (R_WT * t.contact_normal_T).normalized();
  // d: the sensor's x_T in the contact's tangent plane (its y_T where x_T is along n).
  Eigen::Vector3d d_W = R_WT.col(0) - R_WT.col(0).dot(n_W) * n_W;
  if (d_W.norm() < 1e-6) d_W = R_WT.col(1) - R_WT.col(1).dot(n_W) * n_W;
  d_W.normalize();
  Eigen::Matrix3d R_WC;
  R_WC << n_W, d_W, n_W.cross(d_W);
  return R_WC;
}

std::vector<std::string> TacDexGraspParams::validate() const {
  std::vector<std::string> errors = check_fields(*this);
  for (const auto& [key, value] : {std::pair{"facets", facets}, std::pair{"mu_window", mu_window},
                                   std::pair{"G_window", G_window}}) {
    if (std::isfinite(value) && !is_integer(value)) {
      errors.push_back(std::string(kKeyPrefix) + key + " = " + detail::format_value(value) + ": must be an integer");
    }
  }
  for (const auto& [key, value] : {std::pair{"tactile_lower_bound", tactile_lower_bound},
                                   std::pair{"estimate", estimate},
                                   std::pair{"posture_reference", posture_reference}}) {
    if (value != 0.0 && value != 1.0) {
      errors.push_back(std::string(kKeyPrefix) + key + " = " + detail::format_value(value) + ": must be 0 or 1");
    }
  }
  if (!(beta_smooth + beta_penalty > 0.0)) {
    errors.push_back(std::string(kKeyPrefix) + "beta_smooth + beta_penalty must be > 0 (a strictly convex QP)");
  }
  if (mu_init < mu_min) {
    errors.push_back(detail::cross_field_error(kKeyPrefix, "mu_init", mu_init, ">=", "mu_min", mu_min));
  }
  if (mu_max < mu_init) {
    errors.push_back(detail::cross_field_error(kKeyPrefix, "mu_max", mu_max, ">=", "mu_init", mu_init));
  }
  return errors;
}

TacDexGrasp::TacDexGrasp(const Params& params, int joints, int sensors)
    : params_(validated(params)), joints_(joints), estimator_(estimator_settings(params_)),
      qp_(qp_settings(params_)),
      controller_(joints, ContactForceGains{params_.kp, params_.ki, params_.kd}, params_.period_s) {
  if (joints < 1 || sensors < 1) {
    throw std::invalid_argument("tacdexgrasp: needs joints >= 1 and sensors >= 1, got " +
                                std::to_string(joints) + " and " + std::to_string(sensors));
  }
  const auto n = static_cast<size_t>(sensors);
  touching_.reserve(n);
  measured_.reserve(n);
  R_WC_.reserve(n);
  qp_contacts_.reserve(n);
  errors_.assign(n, FingerForceError{Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, joints), {}});
  had_target_.assign(n, false);
  step_.target_W.assign(n, Eigen::Vector3d::Zero());
  step_.normal_min_N.assign(n, 0.0);
  q_command_ = Eigen::VectorXd::Zero(joints);
}

void TacDexGrasp::reset() {
  estimator_.reset();
  qp_.reset();
  controller_.reset();
  std::fill(had_target_.begin(), had_target_.end(), false);
  const size_t n = step_.target_W.size();
  step_ = TacDexGraspStep{};
  step_.target_W.assign(n, Eigen::Vector3d::Zero());
  step_.normal_min_N.assign(n, 0.0);
  q_command_.setZero();
  q_start_.resize(0);
}

void TacDexGrasp::start(const Eigen::VectorXd& q, const Eigen::VectorXd& q_command) {
  reset();
  if (params_.ki > 0.0) {
    controller_.start_from(q, q_command);
  }
  q_command_ = q_command;
  q_start_ = q;
}

GraspEstimate TacDexGrasp::estimate() const {
  if (!step_.updated) return {};
  return GraspEstimate{step_.mu, step_.G_W};
}

void TacDexGrasp::check_observation(const HandObservation& o) const {
  if (o.q.size() != joints_ || o.sensors.tactile.size() != had_target_.size() ||
      o.J_W.size() != had_target_.size()) {
    throw std::invalid_argument("tacdexgrasp: the observation has " + std::to_string(o.q.size()) + " joints, " +
                                std::to_string(o.sensors.tactile.size()) + " sensors and " +
                                std::to_string(o.J_W.size()) + " Jacobians; the policy was built for " +
                                std::to_string(joints_) + " and " + std::to_string(had_target_.size()));
  }
}

void TacDexGrasp::read_contacts(const HandObservation& o) {
  touching_.clear();
  measured_.clear();
  R_WC_.clear();
  for (size_t s = 0; s < o.sensors.tactile.size() && touching_.size() < static_cast<size_t>(kMaxQpContacts); ++s) {
    const TactileObservation& t = o.sensors.tactile[s];
    if (t.normal_N < params_.contact_threshold_N) continue;
    const Eigen::Matrix3d R_WC = contact_frame_W(t);
    const Eigen::Vector3d f_W = -t.f_W();  // the finger's force on the object
    const Eigen::Vector3d x_C = R_WC.transpose() * f_W;
    touching_.push_back(static_cast<int>(s));
    R_WC_.push_back(R_WC);
    measured_.push_back(MeasuredContact{std::max(x_C.x(), 0.0), x_C.tail<2>(), f_W});
  }
}

void TacDexGrasp::solve_targets() {
  const double mu = params_.estimate == 1.0 ? estimator_.mu() : params_.mu_init;
  const Eigen::Vector3d G_W = params_.estimate == 1.0 ? estimator_.G_W()
                                                      : Eigen::Vector3d(0.0, 0.0, params_.G_init_N);
  qp_contacts_.clear();
  for (size_t k = 0; k < touching_.size(); ++k) {
    const auto s = static_cast<size_t>(touching_[k]);
    QpContact c;
    c.R_WC = R_WC_[k];
    const Eigen::Vector3d measured_C(measured_[k].normal_N, measured_[k].tangential_N.x(),
                                     measured_[k].tangential_N.y());
    c.f_previous_C = had_target_[s] ? Eigen::Vector3d(R_WC_[k].transpose() * step_.target_W[s]) : measured_C;
    c.normal_min_N = params_.tactile_lower_bound == 1.0 ? measured_[k].tangential_N.norm() / mu : 0.0;
    qp_contacts_.push_back(c);
  }
  const ContactForceQpSolution& solution = qp_.solve(qp_contacts_, G_W, mu);
  std::fill(had_target_.begin(), had_target_.end(), false);
  for (Eigen::Vector3d& f : step_.target_W) f.setZero();
  std::fill(step_.normal_min_N.begin(), step_.normal_min_N.end(), 0.0);
  for (size_t k = 0; k < touching_.size(); ++k) {
    const auto s = static_cast<size_t>(touching_[k]);
    step_.target_W[s] = solution.force[k].f_W;
    step_.normal_min_N[s] = qp_contacts_[k].normal_min_N;
    had_target_[s] = true;
  }
  step_.fingers_in_touch = static_cast<int>(touching_.size());
  step_.mu = mu;
  step_.G_W = G_W;
  step_.qp_status = solution.status;
  step_.updated = true;
}

const Eigen::VectorXd& TacDexGrasp::update(const HandObservation& o) {
  check_observation(o);
  read_contacts(o);
  estimator_.update(measured_, o.hand_acceleration_W.z());
  solve_targets();
  // Eq. 6 over the fingers in touch, on their normal force only: the tangential force is the
  // passive effect of the normal one (Section 2.1), and pushing a fingertip along the surface
  // to make it would slide the finger.
  for (size_t k = 0; k < touching_.size(); ++k) {
    const auto s = static_cast<size_t>(touching_[k]);
    const Eigen::Vector3d n_W = R_WC_[k].col(0);
    errors_[k].J_W = o.J_W[s];
    errors_[k].error_W = (n_W.dot(step_.target_W[s] - measured_[k].f_W)) * n_W;
  }
  const bool from_start = params_.posture_reference == 1.0 && q_start_.size() == o.q.size();
  q_command_ = controller_.update(from_start ? q_start_ : o.q, std::span<const FingerForceError>(errors_.data(), touching_.size()));
  return q_command_;
}

}  // namespace griplab::policies
