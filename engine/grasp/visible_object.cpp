#include "engine/grasp/visible_object.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace griplab::engine {
namespace {

/// Points below the table by more than this are not the object's (depth noise is ~2 mm).
constexpr double kBelowTableTolerance_m = 0.005;

/// x_F from the principal axis of the points' horizontal coordinates, pointing to +x (or +y).
Eigen::Matrix3d footprint_axes(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p.head<2>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d d = p.head<2>() - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  Eigen::Vector2d x = solver.eigenvectors().col(1);  // eigenvalues ascend
  if (x.x() < 0.0 || (x.x() == 0.0 && x.y() < 0.0)) x = -x;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(x.x(), x.y(), 0.0);
  R.col(2) = Eigen::Vector3d::UnitZ();
  R.col(1) = R.col(2).cross(R.col(0));
  return R;
}

/// Centre of the points' bounds along x_F and y_F, world xy.
Eigen::Vector2d footprint_centre(const std::vector<Eigen::Vector3d>& points, const Eigen::Matrix3d& R_W_F,
                                 Eigen::Vector2d& half_extent) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d q = (R_W_F.transpose() * p).head<2>();
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  half_extent = 0.5 * (hi - lo);
  const Eigen::Vector2d mid_F = 0.5 * (lo + hi);
  return (R_W_F.topLeftCorner<2, 2>() * mid_F);
}

/// The vertical axis of the half-turn completion (header), world xy.
Eigen::Vector2d completion_axis(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& eye_W) {
  Eigen::Vector2d along = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : points) along += p.head<2>();
  along = along / static_cast<double>(points.size()) - eye_W.head<2>();
  if (along.norm() < 1e-9) along = Eigen::Vector2d::UnitX();  // straight down: any axis will do
  along.normalize();
  const Eigen::Vector2d across(-along.y(), along.x());
  double a_lo = std::numeric_limits<double>::infinity(), a_hi = -a_lo, c_lo = a_lo, c_hi = -a_lo;
  for (const Eigen::Vector3d& p : points) {
    const double a = p.head<2>().dot(along), c = p.head<2>().dot(across);
    a_lo = std::min(a_lo, a);
    a_hi = std::max(a_hi, a);
    c_lo = std::min(c_lo, c);
    c_hi = std::max(c_hi, c);
  }
  const double a_mid = std::max(0.5 * (a_lo + a_hi), a_lo + 0.5 * (c_hi - c_lo));
  return a_mid * along + 0.5 * (c_lo + c_hi) * across;
}

}  // namespace

double width_along(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& d_W) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    const double s = p.dot(d_W);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return points.empty() ? 0.0 : hi - lo;
}

VisibleObjectEstimate estimate_visible_object(std::span<const Eigen::Vector3d> points_W, double table_z_m,
                                              const std::optional<Eigen::Vector3d>& eye_W, double edge_allowance_m,
                                              std::span<const Eigen::Vector3d> normals_W) {
  if (!normals_W.empty() && normals_W.size() != points_W.size()) {
    throw std::invalid_argument("estimate_visible_object: one normal per point, or none");
  }
  std::vector<Eigen::Vector3d> seen, seen_normals;
  seen.reserve(points_W.size());
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    const Eigen::Vector3d& p = points_W[i];
    if (!p.allFinite() || p.z() < table_z_m - kBelowTableTolerance_m) continue;
    seen.push_back(p);
    const Eigen::Vector3d n = normals_W.empty() ? Eigen::Vector3d::Zero() : normals_W[i];
    seen_normals.push_back(n.allFinite() ? n : Eigen::Vector3d::Zero());
  }
  if (seen.size() < kMinVisiblePoints) {
    return {std::nullopt, "the camera saw " + std::to_string(seen.size()) + " points of the object (at least " +
                              std::to_string(kMinVisiblePoints) + " are needed)"};
  }
  VisibleObject v;
  v.points_used = seen.size();
  for (const Eigen::Vector3d& p : seen) v.centroid_W += p;
  v.centroid_W /= static_cast<double>(seen.size());
  v.shape_W = seen;
  v.shape_normals_W = seen_normals;
  v.completed = eye_W.has_value();
  if (eye_W) {
    const Eigen::Vector2d centre_xy = completion_axis(seen, *eye_W);
    for (const Eigen::Vector3d& p : seen) {
      v.shape_W.emplace_back(2.0 * centre_xy.x() - p.x(), 2.0 * centre_xy.y() - p.y(), p.z());
    }
    for (const Eigen::Vector3d& n : seen_normals) v.shape_normals_W.emplace_back(-n.x(), -n.y(), n.z());
    for (Eigen::Vector3d& p : v.shape_W) {
      const Eigen::Vector2d out = p.head<2>() - centre_xy;
      if (out.norm() > 1e-9) p.head<2>() += edge_allowance_m * out.normalized();
    }
    const std::size_t upper = v.shape_W.size();
    v.shape_W.reserve(2 * upper);  // the loop reads elements it copies
    for (std::size_t i = 0; i < upper; ++i) v.shape_W.emplace_back(v.shape_W[i].x(), v.shape_W[i].y(), table_z_m);
    v.shape_normals_W.resize(v.shape_W.size(), Eigen::Vector3d::Zero());
  }
  const Eigen::Matrix3d R_W_F = footprint_axes(v.shape_W);
  const Eigen::Vector2d origin_xy = footprint_centre(v.shape_W, R_W_F, v.half_extent_F);
  v.T_W_F.linear() = R_W_F;
  v.T_W_F.translation() = Eigen::Vector3d(origin_xy.x(), origin_xy.y(), table_z_m);
  v.top_z_m = table_z_m;
  for (const Eigen::Vector3d& p : v.shape_W) v.top_z_m = std::max(v.top_z_m, p.z());
  v.com_estimate_W = v.T_W_F.translation() + Eigen::Vector3d(0.0, 0.0, 0.5 * (v.top_z_m - table_z_m));
  return {std::move(v), ""};
}

}  // namespace griplab::engine
