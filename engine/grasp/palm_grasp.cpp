#include "engine/grasp/palm_grasp.h"

#include "engine/frame_align.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace griplab::engine {
namespace {

constexpr double kTiltScale_rad = 0.35;

PalmCandidate make_candidate(const VisibleObject& object, const HandPregraspGeometry& hand, const Eigen::Vector3d& d_W,
                             double tilt_rad, double lift_m) {
  PalmCandidate c;
  c.axis_W = d_W;
  c.tilt_rad = tilt_rad;
  c.lift_m = lift_m;
  const Eigen::Matrix3d R0 = align(hand.axis_B, hand.back_B, d_W, Eigen::Vector3d::UnitZ());
  c.T_W_B.linear() = Eigen::AngleAxisd(tilt_rad, d_W).toRotationMatrix() * R0;
  const Eigen::Vector3d centre_W(object.T_W_F.translation().x(), object.T_W_F.translation().y(),
                                 object.com_estimate_W.z() + lift_m);
  c.T_W_B.translation() = centre_W - c.T_W_B.linear() * hand.centre_B;
  return c;
}

}  // namespace

std::vector<PalmCandidate> palm_candidates(const VisibleObject& object, const HandPregraspGeometry& hand,
                                           const GraspSearchSettings& settings) {
  const double opening_m = hand.axis_B.norm();
  std::vector<PalmCandidate> out;
  for (int k = 0; k < settings.directions; ++k) {
    const double psi = 2.0 * std::numbers::pi * k / settings.directions;
    const Eigen::Vector3d d_W = object.T_W_F.linear() * Eigen::Vector3d(std::cos(psi), std::sin(psi), 0.0);
    const double width_m = width_along(object.shape_W, d_W);
    if (width_m + 2.0 * settings.margin_m >= opening_m) continue;
    for (const double tilt : settings.tilts_rad) {
      for (const double lift : settings.lifts_m) {
        PalmCandidate c = make_candidate(object, hand, d_W, tilt, lift);
        c.width_m = width_m;
        const Eigen::Vector3d centre_W = c.T_W_B * hand.centre_B;
        const Eigen::Vector3d r = object.com_estimate_W - centre_W;
        const double com_offset_m = (r - r.dot(d_W) * d_W).norm();
        c.score = 1.0 - width_m / opening_m - settings.com_weight * com_offset_m / opening_m -
                  settings.tilt_weight * std::abs(tilt) / kTiltScale_rad;
        out.push_back(c);
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const PalmCandidate& a, const PalmCandidate& b) { return a.score > b.score; });
  return out;
}

PalmPrediction predict_palm_grasp(const VisibleObject& object, const HandPregraspGeometry& hand,
                                  const PregraspClearance& clearance, const GraspSearchSettings& settings) {
  const std::vector<PalmCandidate> candidates = palm_candidates(object, hand, settings);
  if (candidates.empty()) {
    PalmPrediction p;
    std::ostringstream why;
    why.precision(3);
    why << "the object is wider than the hand's pre-grasp opening (" << 1e3 * hand.axis_B.norm()
        << " mm, less twice the margin) in every direction";
    p.no_grasp_reason = why.str();
    return p;
  }
  return first_clear(candidates, settings.margin_m,
                     [&](const PalmCandidate& c) { return clearance.clear_of(c.T_W_B, settings.margin_m); });
}

}  // namespace griplab::engine
