#include "engine/contact_patch.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace griplab::engine {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Convex hull, counter-clockwise (Andrew's monotone chain).
std::vector<Eigen::Vector2d> convex_hull(std::span<const Eigen::Vector2d> points) {
  std::vector<Eigen::Vector2d> p(points.begin(), points.end());
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower chain
    while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross2(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

/// Integral of |r| over the triangle (0, a, b), with the origin at the apex: in polar
/// coordinates about the foot of the perpendicular from 0 onto the edge ab (distance h, edge
/// parameter u), the integral is F(u_b) - F(u_a) with F(u) = h/6 (u sqrt(h^2 + u^2) +
/// h^2 asinh(u / h)).
double first_moment_of_triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d edge = b - a;
  const double length = edge.norm();
  if (length == 0.0) return 0.0;
  const Eigen::Vector2d t = edge / length;
  const double h = std::abs(cross2(t, a));  // distance from the apex to the edge's line
  if (h == 0.0) return 0.0;
  const double ua = a.dot(t);
  const double ub = b.dot(t);
  const auto F = [h](double u) {
    return h / 6.0 * (u * std::sqrt(h * h + u * u) + h * h * std::asinh(u / h));
  };
  return F(ub) - F(ua);
}

}  // namespace

double uniform_patch_twist_arm_m(std::span<const Eigen::Vector2d> points,
                                 const Eigen::Vector2d& centre) {
  const std::vector<Eigen::Vector2d> hull = convex_hull(points);
  if (hull.size() < 2) return 0.0;
  double area = 0.0;
  double moment = 0.0;
  for (std::size_t i = 0; i < hull.size() && hull.size() >= 3; ++i) {
    const Eigen::Vector2d a = hull[i] - centre;
    const Eigen::Vector2d b = hull[(i + 1) % hull.size()] - centre;
    area += 0.5 * cross2(a, b);
    moment += first_moment_of_triangle(a, b);
  }
  // Degenerate hulls (collinear points) are strips: the mean distance along a uniformly
  // pressed segment of length L from its middle is L / 4.
  double extent = 0.0;
  for (const Eigen::Vector2d& p : hull) {
    for (const Eigen::Vector2d& q : hull) extent = std::max(extent, (p - q).norm());
  }
  constexpr double kThinPatch = 1e-6;  // area below this fraction of extent^2: a strip
  if (hull.size() < 3 || area <= kThinPatch * extent * extent) return 0.25 * extent;
  return moment / area;
}

double hertz_contact_radius_m(double normal_N, double radius_m, double modulus_eff_Pa) {
  if (!(normal_N > 0.0) || !(radius_m > 0.0) || !(modulus_eff_Pa > 0.0)) return 0.0;
  return std::cbrt(3.0 * normal_N * radius_m / (4.0 * modulus_eff_Pa));
}

double hertz_twist_arm_m(double normal_N, double radius_m, double modulus_eff_Pa) {
  return 3.0 * std::numbers::pi / 16.0 * hertz_contact_radius_m(normal_N, radius_m, modulus_eff_Pa);
}

}  // namespace griplab::engine
