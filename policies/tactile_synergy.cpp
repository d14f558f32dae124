#include "policies/tactile_synergy.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace griplab::policies {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::shared_ptr<const GraspSynergy> checked_synergy(const TactileSynergyParams& params,
                                                    const HandPolicyContext& context) {
  detail::throw_if_invalid(TactileSynergy::kName, params.validate());
  const std::string what = std::string(TactileSynergy::kName) + ": ";
  if (!context.synergy) {
    throw std::invalid_argument(what + "needs a grasp synergy (grasp.synergy, from the hand card's [[hand.synergies]])");
  }
  if (context.synergy->joint_count() != context.joints) {
    throw std::invalid_argument(what + "the synergy's postures have " + std::to_string(context.synergy->joint_count()) +
                                " joints, the hand " + std::to_string(context.joints));
  }
  for (const int s : context.synergy->sensors()) {
    if (s >= context.sensors) throw std::invalid_argument(what + "the synergy names sensor " + std::to_string(s) +
                                                          " of a hand with " + std::to_string(context.sensors));
  }
  return context.synergy;
}

}  // namespace

double band_size_step_m(double normal_N, double normal_low_N, double normal_high_N, double K_m_per_N) {
  if (normal_N < normal_low_N) return -K_m_per_N * (normal_low_N - normal_N);
  if (normal_N > normal_high_N) return K_m_per_N * (normal_N - normal_high_N);
  return 0.0;
}

double angle_from_gravity_rad(const Eigen::Vector3d& f_W) {
  const double norm = f_W.norm();
  if (!(norm > 0.0)) return 0.0;
  return std::acos(std::clamp(-f_W.z() / norm, -1.0, 1.0));
}

TactileSynergy::TactileSynergy(const Params& params, const HandPolicyContext& context)
    : params_(params), synergy_(checked_synergy(params, context)), sensors_(context.sensors),
      target_W_(static_cast<std::size_t>(context.sensors), Eigen::Vector3d::Zero()) {
  reset();
}

void TactileSynergy::reset() {
  state_ = State::close;
  established_ = false;
  armed_ = false;
  carrying_ = false;
  load_s_ = against_s_ = 0.0;
  size_m_ = synergy_->max_size_m();
  normal_N_ = tangential_N_ = 0.0;
  net_force_W_.setZero();
  touching_ = 0;
  thumb_touching_ = false;
  estimate_ = GraspEstimate{};
  std::fill(target_W_.begin(), target_W_.end(), Eigen::Vector3d::Zero());
  q_command_ = synergy_->posture(size_m_);
}

void TactileSynergy::start(const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*q_command*/) {
  // The hand opens at the synergy's largest size, its pre-grasp; the command starts there.
  reset();
}

HandPolicyStage TactileSynergy::stage() const {
  if (state_ == State::release) return HandPolicyStage::releasing;
  return established_ ? HandPolicyStage::grasping : HandPolicyStage::closing;
}

void TactileSynergy::read(const Observation& sensors) {
  if (static_cast<int>(sensors.tactile.size()) != sensors_) {
    throw std::invalid_argument(std::string(kName) + ": the observation has " + std::to_string(sensors.tactile.size()) +
                                " tactile readings, the hand " + std::to_string(sensors_));
  }
  normal_N_ = tangential_N_ = 0.0;
  net_force_W_.setZero();
  touching_ = 0;
  thumb_touching_ = false;
  const std::vector<int>& used = synergy_->sensors();
  for (const int s : used) {
    const TactileObservation& t = sensors.tactile[static_cast<std::size_t>(s)];
    normal_N_ += t.normal_N;
    net_force_W_ += t.f_W();
    if (t.normal_N >= params_.contact_threshold_N) {
      ++touching_;
      if (s == used.front()) thumb_touching_ = true;
    }
  }
  normal_N_ /= static_cast<double>(used.size());
  // The part of F that pushes the fingers up is a support taking the object (header).
  Eigen::Vector3d load_W = net_force_W_;
  load_W.z() = std::min(load_W.z(), 0.0);
  tangential_N_ = load_W.norm() / static_cast<double>(used.size());
}

void TactileSynergy::step_state() {
  // Stage 1 on the table: the offset alone; G f_t from the lift on (header).
  const double low_N = (carrying_ ? params_.G * tangential_N_ : 0.0) + params_.normal_offset_N;
  const double high_N = low_N + params_.band_width_N;
  const double net_N = net_force_W_.norm();
  const double angle_rad = angle_from_gravity_rad(net_force_W_);
  switch (state_) {
    case State::close:
      size_m_ -= params_.close_speed_m_s * params_.period_s;
      if (touching_ > 0) state_ = State::grasp;
      break;
    case State::grasp:
      size_m_ += band_size_step_m(normal_N_, low_N, high_N, params_.K_m_per_N);
      if (!established_ && thumb_touching_ && touching_ >= 2 && normal_N_ >= low_N) established_ = true;
      load_s_ = established_ && carrying_ && net_N >= params_.release_min_N && angle_rad < std::numbers::pi / 2
                    ? load_s_ + params_.period_s
                    : 0.0;
      if (load_s_ >= params_.confirm_s - 1e-12) armed_ = true;
      against_s_ = armed_ && net_N >= params_.release_min_N &&
                           angle_rad > std::numbers::pi / 2 + params_.release_margin_deg * kDegToRad
                       ? against_s_ + params_.period_s
                       : 0.0;
      if (against_s_ >= params_.confirm_s - 1e-12) state_ = State::release;
      break;
    case State::release:
      if (touching_ > 0) size_m_ += params_.K_m_per_N * normal_N_;
      break;
  }
  size_m_ = std::clamp(size_m_, synergy_->min_size_m(), synergy_->max_size_m());
  estimate_.grasp_size_m = size_m_;
  estimate_.normal_low_N = low_N;
  estimate_.normal_high_N = high_N;
  estimate_.normal_N = normal_N_;
  estimate_.tangential_N = tangential_N_;
}

const Eigen::VectorXd& TactileSynergy::update(const HandObservation& observation) {
  read(observation.sensors);
  carrying_ = observation.carrying;
  step_state();
  // Traces: the band's low threshold along each touching sensor's contact normal, on the object.
  for (const int s : synergy_->sensors()) {
    const TactileObservation& t = observation.sensors.tactile[static_cast<std::size_t>(s)];
    const Eigen::Vector3d n_W = (t.T_W_T.linear() * t.contact_normal_T).normalized();
    target_W_[static_cast<std::size_t>(s)] = state_ == State::grasp ? Eigen::Vector3d(estimate_.normal_low_N * n_W)
                                                                     : Eigen::Vector3d::Zero();
  }
  q_command_ = synergy_->posture(size_m_);
  return q_command_;
}

}  // namespace griplab::policies
