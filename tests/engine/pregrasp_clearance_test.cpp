// FCL clearances of hand links from the table and an object (engine/grasp/pregrasp_clearance.h)
// against closed forms: a box over the table (box-plane), two spheres (within the 1.5 % the
// hull of a sphere's points adds, and never more than the truth), overlap and containment.

#include "engine/grasp/pregrasp_clearance.h"

#include <gtest/gtest.h>

namespace griplab::engine {
namespace {

std::vector<Eigen::Vector3d> cube_points(const Eigen::Vector3d& centre, double half) {
  RayBodyGeometry g;
  g.add_box(Eigen::Isometry3d(Eigen::Translation3d(centre)), Eigen::Vector3d::Constant(2.0 * half));
  return hull_points(g);
}

std::vector<Eigen::Vector3d> sphere_points(const Eigen::Vector3d& centre, double radius) {
  RayBodyGeometry g;
  g.spheres_B.emplace_back(centre.x(), centre.y(), centre.z(), radius);
  return hull_points(g);
}

Eigen::Isometry3d at(const Eigen::Vector3d& p) { return Eigen::Isometry3d(Eigen::Translation3d(p)); }

TEST(PregraspClearance, ABoxOverTheTableIsItsHeightLessItsHalfSize) {
  const std::vector<Eigen::Vector3d> far_object = cube_points(Eigen::Vector3d(3.0, 0.0, 0.5), 0.02);
  const PregraspClearance c({cube_points(Eigen::Vector3d::Zero(), 0.01)}, 0.0, far_object);
  for (const double h : {0.011, 0.02, 0.05, 0.3}) {
    EXPECT_NEAR(c.clearance_m(at(Eigen::Vector3d(0.1, -0.2, h))), h - 0.01, 1e-6) << h;
  }
  // Turned 45 degrees about x, its lowest edge is half a diagonal below its centre.
  Eigen::Isometry3d T = at(Eigen::Vector3d(0.0, 0.0, 0.05));
  T.linear() = Eigen::AngleAxisd(0.25 * 3.141592653589793, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NEAR(c.clearance_m(T), 0.05 - 0.01 * std::sqrt(2.0), 1e-6);
  EXPECT_EQ(c.clearance_m(at(Eigen::Vector3d(0.0, 0.0, 0.005))), 0.0) << "into the table";
}

TEST(PregraspClearance, TwoSpheresAreTheirCentresDistanceLessBothRadii) {
  const double r_link = 0.01, r_object = 0.03;
  const PregraspClearance c({sphere_points(Eigen::Vector3d::Zero(), r_link)}, -1.0,
                            sphere_points(Eigen::Vector3d(0.0, 0.0, 0.2), r_object));
  for (const double d : {0.045, 0.06, 0.1, 0.5}) {
    const Eigen::Vector3d p = Eigen::Vector3d(0.0, 0.0, 0.2) + d * Eigen::Vector3d(0.6, 0.0, 0.8);
    const double truth = d - r_link - r_object;
    const double found = c.clearance_m(at(p));
    EXPECT_LE(found, truth + 1e-9) << d;
    EXPECT_GE(found, truth - 0.015 * (r_link + r_object)) << d;
  }
}

TEST(PregraspClearance, OverlapAndContainmentAreContact) {
  const PregraspClearance c({cube_points(Eigen::Vector3d::Zero(), 0.005)}, -1.0,
                            cube_points(Eigen::Vector3d(0.0, 0.0, 0.2), 0.05));
  EXPECT_EQ(c.clearance_m(at(Eigen::Vector3d(0.0, 0.0, 0.25))), 0.0) << "across a face";
  EXPECT_EQ(c.clearance_m(at(Eigen::Vector3d(0.01, 0.0, 0.2))), 0.0) << "wholly inside";
  EXPECT_FALSE(c.clear_of(at(Eigen::Vector3d(0.01, 0.0, 0.2)), 0.0));
  EXPECT_TRUE(c.clear_of(at(Eigen::Vector3d(0.0, 0.0, 0.26)), 0.0049));
  EXPECT_FALSE(c.clear_of(at(Eigen::Vector3d(0.0, 0.0, 0.26)), 0.0051)) << "5 mm apart: not clear of 5.1 mm";
}

TEST(PregraspClearance, RefusesAnObjectWithoutVolume) {
  const std::vector<Eigen::Vector3d> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_THROW(PregraspClearance({cube_points(Eigen::Vector3d::Zero(), 0.01)}, 0.0, flat), std::invalid_argument);
  EXPECT_THROW(PregraspClearance({}, 0.0, cube_points(Eigen::Vector3d::Zero(), 0.01)), std::invalid_argument);
}

}  // namespace
}  // namespace griplab::engine
