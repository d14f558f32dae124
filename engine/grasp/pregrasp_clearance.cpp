#include "engine/grasp/pregrasp_clearance.h"

#include "engine/convex_decomposition.h"

#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace griplab::engine {
namespace {

constexpr int kSpherePoints = 200;
/// Fibonacci points are at most ~0.17 rad from any direction for 200 of them; 1/cos(0.17) < 1.015.
constexpr double kSphereInflation = 1.015;
constexpr double kTableHalfSize_m = 2.0;
constexpr double kTableHalfThickness_m = 0.1;

/// A convex hull as FCL geometry with a bounding sphere, in the frame of its points.
struct HullShape {
  std::shared_ptr<fcl::Convexd> convex;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

HullShape make_hull(const std::vector<Eigen::Vector3d>& points) {
  const TriangleMesh hull = convex_hull_mesh(points);
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(hull.vertices_m.begin(), hull.vertices_m.end());
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * hull.triangles.size());
  for (const auto& t : hull.triangles) {
    faces->insert(faces->end(), {3, static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
  }
  HullShape shape;
  shape.convex = std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()), faces);
  for (const Eigen::Vector3d& v : hull.vertices_m) shape.centre += v;
  shape.centre /= static_cast<double>(hull.vertices_m.size());
  for (const Eigen::Vector3d& v : hull.vertices_m) shape.radius_m = std::max(shape.radius_m, (v - shape.centre).norm());
  return shape;
}

double fcl_distance_m(const std::shared_ptr<fcl::CollisionGeometryd>& a, const Eigen::Isometry3d& T_W_a,
                      const std::shared_ptr<fcl::CollisionGeometryd>& b, const Eigen::Isometry3d& T_W_b) {
  const fcl::CollisionObjectd oa(a, fcl::Transform3d(T_W_a.matrix()));
  const fcl::CollisionObjectd ob(b, fcl::Transform3d(T_W_b.matrix()));
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  return std::max(0.0, result.min_distance);
}

}  // namespace

std::vector<Eigen::Vector3d> hull_points(const RayBodyGeometry& surface) {
  std::vector<Eigen::Vector3d> points = surface.vertices_B;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (const Eigen::Vector4d& s : surface.spheres_B) {
    const double r = kSphereInflation * s[3];
    for (int i = 0; i < kSpherePoints; ++i) {
      const double z = 1.0 - (2.0 * i + 1.0) / kSpherePoints;
      const double rho = std::sqrt(1.0 - z * z);
      const double a = golden * i;
      points.push_back(s.head<3>() + r * Eigen::Vector3d(rho * std::cos(a), rho * std::sin(a), z));
    }
  }
  return points;
}

struct PregraspClearance::Impl {
  std::vector<HullShape> links;  ///< palm frame B
  HullShape object;              ///< world frame
  std::shared_ptr<fcl::CollisionGeometryd> table;
  Eigen::Isometry3d T_W_table = Eigen::Isometry3d::Identity();
  double table_z_m = 0.0;

  /// Distance of link `i` at palm pose T_W_B from the table and the object, skipping a query
  /// whose bounding spheres are more than `skip_beyond_m` apart (infinity when both are).
  double link_distance_m(std::size_t i, const Eigen::Isometry3d& T_W_B, double skip_beyond_m) const {
    const HullShape& link = links[i];
    const Eigen::Vector3d c_W = T_W_B * link.centre;
    double d = std::numeric_limits<double>::infinity();
    if (c_W.z() - link.radius_m - table_z_m <= skip_beyond_m) {
      d = std::min(d, fcl_distance_m(link.convex, T_W_B, table, T_W_table));
    }
    if ((c_W - object.centre).norm() - link.radius_m - object.radius_m <= skip_beyond_m) {
      d = std::min(d, fcl_distance_m(link.convex, T_W_B, object.convex, Eigen::Isometry3d::Identity()));
    }
    return d;
  }
};

PregraspClearance::PregraspClearance(const std::vector<std::vector<Eigen::Vector3d>>& links_B, double table_z_m,
                                     const std::vector<Eigen::Vector3d>& object_W)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  set_links(links_B);
  if (object_W.size() < 4) throw std::invalid_argument("PregraspClearance: fewer than 4 object points");
  s.object = make_hull(object_W);
  s.table = std::make_shared<fcl::Boxd>(2.0 * kTableHalfSize_m, 2.0 * kTableHalfSize_m, 2.0 * kTableHalfThickness_m);
  s.T_W_table.translation() = Eigen::Vector3d(0.0, 0.0, table_z_m - kTableHalfThickness_m);
  s.table_z_m = table_z_m;
}

PregraspClearance::~PregraspClearance() = default;
PregraspClearance::PregraspClearance(PregraspClearance&&) noexcept = default;
PregraspClearance& PregraspClearance::operator=(PregraspClearance&&) noexcept = default;

double PregraspClearance::clearance_m(const Eigen::Isometry3d& T_W_B) const {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < impl_->links.size(); ++i) d = std::min(d, impl_->link_distance_m(i, T_W_B, d));
  return d;
}

bool PregraspClearance::clear_of(const Eigen::Isometry3d& T_W_B, double margin_m) const {
  for (std::size_t i = 0; i < impl_->links.size(); ++i) {
    if (impl_->link_distance_m(i, T_W_B, margin_m) <= margin_m) return false;
  }
  return true;
}

int PregraspClearance::link_count() const { return static_cast<int>(impl_->links.size()); }

void PregraspClearance::set_links(const std::vector<std::vector<Eigen::Vector3d>>& links_B) {
  std::vector<HullShape> links;
  for (const std::vector<Eigen::Vector3d>& points : links_B) {
    if (points.size() < 4) continue;
    try {
      links.push_back(make_hull(points));
    } catch (const std::invalid_argument&) {
      // A flat link (no volume) has nothing the check could use.
    }
  }
  if (links.empty()) throw std::invalid_argument("PregraspClearance: no hand link spans a volume");
  impl_->links = std::move(links);
}

}  // namespace griplab::engine
