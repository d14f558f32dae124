#include "engine/grasp/pinch_grasp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace griplab::engine {
namespace {

/// The object's points at one height, seen along a closing axis.
struct Slice {
  double lo = std::numeric_limits<double>::infinity();  ///< extremes along d
  double hi = -std::numeric_limits<double>::infinity();
  double across_lo = std::numeric_limits<double>::infinity();  ///< extent along e = z x d
  double across_hi = -std::numeric_limits<double>::infinity();
  int points = 0;
};

Slice slice_at(const VisibleObject& object, const Eigen::Vector3d& d, const Eigen::Vector3d& e, double h,
               double half_height) {
  Slice s;
  for (const Eigen::Vector3d& p : object.shape_W) {
    if (std::abs(p.z() - h) > half_height) continue;
    ++s.points;
    s.lo = std::min(s.lo, p.dot(d));
    s.hi = std::max(s.hi, p.dot(d));
    s.across_lo = std::min(s.across_lo, p.dot(e));
    s.across_hi = std::max(s.across_hi, p.dot(e));
  }
  return s;
}

/// How squarely the surface faces its pad at one extreme (`side` -1 the low one, +1 the high
/// one): side * d . (the mean known normal of the contact band's points), at least 0.
double facing(const VisibleObject& object, const Eigen::Vector3d& d, const Eigen::Vector3d& e, double h,
              double half_height, double extreme, double centre_across, double half_width, double side) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < object.shape_W.size(); ++i) {
    const Eigen::Vector3d& p = object.shape_W[i];
    if (object.shape_normals_W[i].isZero() || std::abs(p.z() - h) > half_height) continue;
    if (std::abs(p.dot(d) - extreme) > kContactBand_m || std::abs(p.dot(e) - centre_across) > half_width) continue;
    sum += object.shape_normals_W[i];
  }
  if (sum.isZero()) return 0.0;
  return std::max(0.0, side * sum.normalized().dot(d));
}

}  // namespace

JawGeometry JawGeometry::of(const HandSpec& hand, double clearance_m) {
  JawGeometry j;
  j.pad_width_m = hand.pad_width_m;
  j.pad_height_m = hand.pad_height_m;
  j.pad_thickness_m = hand.pad_thickness_m;
  j.max_opening_m = hand.max_opening_m;
  j.clearance_m = clearance_m;
  return j;
}

std::vector<std::vector<Eigen::Vector3d>> JawGeometry::pads_H(double opening_m) const {
  std::vector<std::vector<Eigen::Vector3d>> pads;
  for (const double side : {-1.0, 1.0}) {
    RayBodyGeometry box;
    const Eigen::Vector3d centre(side * (0.5 * opening_m + 0.5 * pad_thickness_m), 0.0, 0.0);
    box.add_box(Eigen::Isometry3d(Eigen::Translation3d(centre)), Eigen::Vector3d(pad_thickness_m, pad_width_m, pad_height_m));
    pads.push_back(box.vertices_B);
  }
  return pads;
}

std::vector<PinchCandidate> pinch_candidates(const VisibleObject& object, const JawGeometry& jaw,
                                             const GraspSearchSettings& settings) {
  const double half_height = 0.5 * jaw.pad_height_m;
  const int directions = std::max(1, settings.directions / 2);
  std::vector<PinchCandidate> out;
  for (int k = 0; k < directions; ++k) {
    const double psi = std::numbers::pi * k / directions;
    const Eigen::Vector3d d = object.T_W_F.linear() * Eigen::Vector3d(std::cos(psi), std::sin(psi), 0.0);
    const Eigen::Vector3d e = Eigen::Vector3d::UnitZ().cross(d);
    for (const double lift : settings.lifts_m) {
      const double h = object.com_estimate_W.z() + lift;
      const Slice s = slice_at(object, d, e, h, half_height);
      if (s.points < 3) continue;
      PinchCandidate c;
      c.axis_W = d;
      c.lift_m = lift;
      c.width_m = s.hi - s.lo;
      const double allowance_m = object.completed ? kHiddenSideAllowance_m : 0.0;
      c.pregrasp.opening_m = c.width_m + 2.0 * (jaw.clearance_m + allowance_m);
      if (c.pregrasp.opening_m > jaw.max_opening_m) continue;
      const double across = 0.5 * (s.across_lo + s.across_hi);
      c.pregrasp.T_W_H.linear().col(0) = d;
      c.pregrasp.T_W_H.linear().col(1) = e;
      c.pregrasp.T_W_H.linear().col(2) = Eigen::Vector3d::UnitZ();
      c.pregrasp.T_W_H.translation() = 0.5 * (s.lo + s.hi) * d + across * e + h * Eigen::Vector3d::UnitZ();
      const double half_width = 0.5 * jaw.pad_width_m;
      c.antipodal = std::min(facing(object, d, e, h, half_height, s.lo, across, half_width, -1.0),
                             facing(object, d, e, h, half_height, s.hi, across, half_width, 1.0));
      const Eigen::Vector3d r = object.com_estimate_W - c.pregrasp.T_W_H.translation();
      const double com_offset_m = (r - r.dot(d) * d).norm();
      c.score = c.antipodal - settings.com_weight * com_offset_m / jaw.max_opening_m;
      out.push_back(c);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const PinchCandidate& a, const PinchCandidate& b) { return a.score > b.score; });
  return out;
}

PinchPrediction predict_pinch_grasp(const VisibleObject& object, const JawGeometry& jaw, PregraspClearance& clearance,
                                    const GraspSearchSettings& settings) {
  const std::vector<PinchCandidate> candidates = pinch_candidates(object, jaw, settings);
  if (candidates.empty()) {
    PinchPrediction p;
    std::ostringstream why;
    why << "no slice of the object fits the jaw's opening (" << 1e3 * jaw.max_opening_m
        << " mm, with the hand clearance on each side)";
    p.no_grasp_reason = why.str();
    return p;
  }
  return first_clear(candidates, settings.margin_m, [&](const PinchCandidate& c) {
    clearance.set_links(jaw.pads_H(c.pregrasp.opening_m));
    return clearance.clear_of(c.pregrasp.T_W_H, settings.margin_m);
  });
}

}  // namespace griplab::engine
