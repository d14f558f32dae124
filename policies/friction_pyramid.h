#pragma once
// The linearized friction cone of one contact (TacDexGrasp Eqs. 3-4,
// `../shared/papers/tacdexgrasp.txt`), and the Euclidean projection onto it.
//
// Coordinates are the contact's frame C: x = (x_n, x_d, x_c), x_n along the inward normal (the
// push of the finger into the object), x_d, x_c the two tangents. The set is the regular
// k-facet pyramid inscribed in the Coulomb cone |x_t| <= mu x_n, truncated in x_n:
//
//   lower <= x_n <= upper,
//   facet j (j = 0..k-1):  cos(theta_j) x_d + sin(theta_j) x_c <= mu cos(pi/k) x_n,
//                          theta_j = 2 pi j / k.
//
// The pyramid's edges lie on the true cone (at angles theta_j +- pi/k, radius mu x_n), so it never
// allows more friction than mu: inscribed, as the QP's safety needs.
//
// Projection, exact and closed form. With Q the unit polygon, the set is {x_n in [lower, upper],
// x_t in x_n Q}; h(x_n) = (x_n - p_n)^2 + dist^2(p_t, x_n Q) is strictly convex, so the nearest
// point's x_n is the untruncated pyramid's (a cone projection: inside, on facet j, on one of its
// edges, or at the apex) clamped to [lower, upper]; its x_t is then p_t's nearest point in
// x_n Q. The facet j that faces p_t (the largest cos(theta_j) p_d + sin(theta_j) p_c) is the only
// facet the nearest point can lie on, besides its neighbour at an edge.

#include <Eigen/Core>

#include <vector>

namespace griplab::policies {

/// The constraints that hold a projected point, with the weights w >= 0 that write the
/// projection's displacement p - x as a sum of their outward normals (the normal cone):
///   p - x = w_lower (-e_n) + w_upper e_n + w_facet a_facet + w_edge a_edge_facet,
/// a_j = (-mu cos(pi/k), cos(theta_j), sin(theta_j)). Unused weights are 0; facet indices -1.
struct PyramidActiveSet {
  double w_lower = 0.0;
  double w_upper = 0.0;
  int facet = -1;
  double w_facet = 0.0;
  int edge_facet = -1;  ///< the neighbouring facet, when the point is on an edge
  double w_edge = 0.0;
};

/// An orthogonal projector of R^3 in one of four forms: the identity, the removal of one unit
/// axis (I - a a^T), the keeping of one (a a^T), or zero. Cheap to rotate: R P R^T is the same
/// form about R a.
struct AxisProjector {
  enum class Kind { identity, remove_axis, keep_axis, zero };
  Kind kind = Kind::zero;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  ///< unit, for remove_axis and keep_axis

  [[nodiscard]] Eigen::Matrix3d matrix() const;
};

struct PyramidProjection {
  Eigen::Vector3d x_C = Eigen::Vector3d::Zero();  ///< the nearest point of the set [N]
  /// A generalized derivative dx/dp (the projection is piecewise affine; this is the
  /// derivative of the piece that holds p): an orthogonal projector of rank 0..3.
  AxisProjector dx_dp;
  PyramidActiveSet active;
};

class FrictionPyramid final {
 public:
  static constexpr int kMinFacets = 3;
  static constexpr int kMaxFacets = 64;

  /// Throws std::invalid_argument outside [kMinFacets, kMaxFacets].
  explicit FrictionPyramid(int facets);

  [[nodiscard]] int facets() const { return static_cast<int>(normals_.size()); }
  /// (cos theta_j, sin theta_j): facet j's normal in the tangent plane (d, c).
  [[nodiscard]] const Eigen::Vector2d& facet_normal(int j) const { return normals_[static_cast<size_t>(j)]; }
  /// mu cos(pi/k): the tangential force per newton of x_n at a facet's middle (inradius).
  [[nodiscard]] double inradius(double mu) const { return mu * cos_half_angle_; }

  /// The nearest point to p_C of {lower <= x_n <= upper, facets(mu)}. Needs mu > 0 and
  /// 0 <= lower <= upper (the caller's precondition, unchecked here: the QP's hot path).
  [[nodiscard]] PyramidProjection project(const Eigen::Vector3d& p_C, double mu, double lower,
                                          double upper) const;

 private:
  [[nodiscard]] int facet_facing(const Eigen::Vector2d& p_t) const;

  std::vector<Eigen::Vector2d> normals_;
  double cos_half_angle_;   // cos(pi/k)
  double sin_half_angle_;   // sin(pi/k)
  double cos_facet_angle_;  // cos(2 pi/k)
  double sin_facet_angle_;  // sin(2 pi/k)
};

}  // namespace griplab::policies
