#include "policies/friction_pyramid.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace griplab::policies {
namespace {

// The work is done in the facet's own coordinates L = (x_n, s, r): s along facet j's normal in
// the tangent plane, r along its edge (the normal turned +90 degrees). Facet j is s <= a x_n,
// its edges are the rays (1, a, +-b) x_n, with a = mu cos(pi/k), b = mu sin(pi/k).
struct FacetFrame {
  double a;  // inradius per newton of x_n
  double b;  // half edge per newton of x_n
};

enum class ConePiece { inside, facet, edge, apex };

struct ConePoint {
  Eigen::Vector3d x_L;
  ConePiece piece;
};

// The nearest point of the untruncated pyramid, for p_L on facet j's side.
ConePoint project_on_cone(const Eigen::Vector3d& p_L, const FacetFrame& f) {
  const double pn = p_L.x(), s = p_L.y(), r = p_L.z();
  if (s <= f.a * pn) return {p_L, ConePiece::inside};
  const double excess = (s - f.a * pn) / (1.0 + f.a * f.a);
  const double xn_facet = pn + f.a * excess;
  if (std::abs(r) <= f.b * xn_facet) {
    return {{xn_facet, s - excess, r}, ConePiece::facet};
  }
  const double side = r >= 0.0 ? 1.0 : -1.0;
  const Eigen::Vector3d edge(1.0, f.a, side * f.b);
  const double along = p_L.dot(edge) / edge.squaredNorm();
  if (along <= 0.0) return {Eigen::Vector3d::Zero(), ConePiece::apex};
  return {along * edge, ConePiece::edge};
}

// The derivative of the untruncated pyramid's projection on each piece, in L.
AxisProjector cone_piece_derivative(ConePiece piece, const FacetFrame& f, double side) {
  switch (piece) {
    case ConePiece::inside: return {AxisProjector::Kind::identity, Eigen::Vector3d::Zero()};
    case ConePiece::facet:
      return {AxisProjector::Kind::remove_axis, Eigen::Vector3d(-f.a, 1.0, 0.0).normalized()};
    case ConePiece::edge:
      return {AxisProjector::Kind::keep_axis, Eigen::Vector3d(1.0, f.a, side * f.b).normalized()};
    case ConePiece::apex: break;
  }
  return {};
}

}  // namespace

Eigen::Matrix3d AxisProjector::matrix() const {
  switch (kind) {
    case Kind::identity: return Eigen::Matrix3d::Identity();
    case Kind::remove_axis: return Eigen::Matrix3d::Identity() - axis * axis.transpose();
    case Kind::keep_axis: return axis * axis.transpose();
    case Kind::zero: break;
  }
  return Eigen::Matrix3d::Zero();
}

FrictionPyramid::FrictionPyramid(int facets) {
  if (facets < kMinFacets || facets > kMaxFacets) {
    throw std::invalid_argument("FrictionPyramid: facets = " + std::to_string(facets) + " is outside [" +
                                std::to_string(kMinFacets) + ", " + std::to_string(kMaxFacets) + "]");
  }
  const double facet_angle = 2.0 * std::numbers::pi / facets;
  normals_.reserve(static_cast<size_t>(facets));
  for (int j = 0; j < facets; ++j) {
    normals_.emplace_back(std::cos(j * facet_angle), std::sin(j * facet_angle));
  }
  cos_half_angle_ = std::cos(0.5 * facet_angle);
  sin_half_angle_ = std::sin(0.5 * facet_angle);
  cos_facet_angle_ = std::cos(facet_angle);
  sin_facet_angle_ = std::sin(facet_angle);
}

int FrictionPyramid::facet_facing(const Eigen::Vector2d& p_t) const {
  int best = 0;
  double best_support = normals_[0].dot(p_t);
  for (int j = 1; j < facets(); ++j) {
    const double support = normals_[static_cast<size_t>(j)].dot(p_t);
    if (support > best_support) {
      best = j;
      best_support = support;
    }
  }
  return best;
}

PyramidProjection FrictionPyramid::project(const Eigen::Vector3d& p_C, double mu, double lower,
                                           double upper) const {
  const Eigen::Vector2d p_t = p_C.tail<2>();
  const int j = facet_facing(p_t);
  const Eigen::Vector2d& n_j = normals_[static_cast<size_t>(j)];
  const Eigen::Vector2d e_j(-n_j.y(), n_j.x());
  Eigen::Matrix3d C_from_L = Eigen::Matrix3d::Zero();  // columns: e_n, (0, n_j), (0, e_j)
  C_from_L(0, 0) = 1.0;
  C_from_L.block<2, 1>(1, 1) = n_j;
  C_from_L.block<2, 1>(1, 2) = e_j;
  const Eigen::Vector3d p_L = C_from_L.transpose() * p_C;
  const FacetFrame f{mu * cos_half_angle_, mu * sin_half_angle_};

  // x_n: the cone's, clamped; then x_t: p_t's nearest point in the section x_n Q.
  const ConePoint cone = project_on_cone(p_L, f);
  const bool at_lower = cone.x_L.x() <= lower;
  const bool at_upper = !at_lower && cone.x_L.x() >= upper;
  const double xn = at_lower ? lower : (at_upper ? upper : cone.x_L.x());
  const bool on_facet = p_L.y() > f.a * xn;
  const bool on_edge = on_facet && std::abs(p_L.z()) > f.b * xn;
  const double side = p_L.z() >= 0.0 ? 1.0 : -1.0;
  Eigen::Vector3d x_L(xn, p_L.y(), p_L.z());
  if (on_facet) x_L.y() = f.a * xn;
  if (on_edge) x_L.z() = side * f.b * xn;

  PyramidProjection out;
  out.x_C = C_from_L * x_L;
  // Truncated: x_n is fixed; x_t follows p_t (inside), or only along the facet's edge (on it).
  AxisProjector dx_dp_L;
  if (!at_lower && !at_upper) {
    dx_dp_L = cone_piece_derivative(cone.piece, f, side);
  } else if (!on_facet) {
    dx_dp_L = {AxisProjector::Kind::remove_axis, Eigen::Vector3d::UnitX()};
  } else if (!on_edge) {
    dx_dp_L = {AxisProjector::Kind::keep_axis, Eigen::Vector3d::UnitZ()};
  }
  out.dx_dp = {dx_dp_L.kind, C_from_L * dx_dp_L.axis};

  // The normal cone: p - x = sum of w * outward normal, the normals in L being facet j's
  // (-a, 1, 0), its neighbour's (-a, cos(2pi/k), side sin(2pi/k)) and the bounds' (-+1, 0, 0).
  const Eigen::Vector3d v_L = p_L - x_L;
  PyramidActiveSet& set = out.active;
  if (on_facet) {
    set.facet = j;
    if (on_edge) {
      set.edge_facet = (j + (side > 0.0 ? 1 : facets() - 1)) % facets();
      set.w_edge = side * v_L.z() / sin_facet_angle_;
    }
    set.w_facet = v_L.y() - set.w_edge * cos_facet_angle_;
  }
  const double normal_left = v_L.x() + f.a * (set.w_facet + set.w_edge);
  if (at_lower) set.w_lower = -normal_left;
  if (at_upper) set.w_upper = normal_left;
  return out;
}

}  // namespace griplab::policies
