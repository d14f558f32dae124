// The push on the object after the lift (experiments/object_push.h): its direction from the two
// angles, its time window, and the refused values.

#include "experiments/object_push.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace griplab::experiments {
namespace {

constexpr double kTight = 1e-12;

TEST(ObjectPush, DirectionIsAzimuthAboutZThenElevationUp) {
  ObjectPush p;
  p.azimuth_rad = std::numbers::pi / 2.0;
  EXPECT_LT((p.direction_W() - Eigen::Vector3d::UnitY()).norm(), kTight);
  p.elevation_rad = -std::numbers::pi / 2.0;
  EXPECT_LT((p.direction_W() + Eigen::Vector3d::UnitZ()).norm(), kTight) << "straight down";
  p.azimuth_rad = 0.3;
  p.elevation_rad = 0.4;
  const Eigen::Vector3d d = p.direction_W();
  EXPECT_NEAR(d.norm(), 1.0, kTight);
  EXPECT_NEAR(std::atan2(d.y(), d.x()), 0.3, kTight);
  EXPECT_NEAR(std::asin(d.z()), 0.4, kTight);
}

TEST(ObjectPush, ActsOnlyInsideItsWindow) {
  ObjectPush p;
  p.force_N = 2.0;
  p.start_s = 0.5;
  p.duration_s = 0.2;
  EXPECT_TRUE(p.force_W(0.4999).isZero());
  EXPECT_LT((p.force_W(0.5) - Eigen::Vector3d(2.0, 0.0, 0.0)).norm(), kTight);
  EXPECT_LT((p.force_W(0.6999) - Eigen::Vector3d(2.0, 0.0, 0.0)).norm(), kTight);
  EXPECT_TRUE(p.force_W(0.7).isZero()) << "[start, start + duration)";
  p.force_N = 0.0;
  EXPECT_FALSE(p.active());
  EXPECT_TRUE(p.force_W(0.6).isZero());
}

TEST(ObjectPush, RefusesBadValuesAndAPushPastTheTrialsEnd) {
  EXPECT_TRUE(ObjectPush{}.validate(0.0).empty()) << "no push: nothing to check against the trial";
  ObjectPush p;
  p.force_N = 1.0;
  EXPECT_TRUE(p.validate(0.7).empty());
  ASSERT_EQ(p.validate(0.69).size(), 1u);
  EXPECT_NE(p.validate(0.69)[0].find("protocol.push_start_s + push_duration_s = 0.7 s"), std::string::npos)
      << p.validate(0.69)[0];
  ObjectPush bad;
  bad.force_N = -1.0;
  bad.duration_s = 0.0;
  bad.elevation_rad = 2.0;
  bad.start_s = std::nan("");
  const std::vector<std::string> errors = bad.validate(10.0);
  ASSERT_EQ(errors.size(), 4u);
  for (const char* key : {"protocol.push_N", "protocol.push_duration_s", "protocol.push_elevation_rad",
                          "protocol.push_start_s"}) {
    bool named = false;
    for (const std::string& e : errors) named = named || e.find(key) != std::string::npos;
    EXPECT_TRUE(named) << key;
  }
}

}  // namespace
}  // namespace griplab::experiments
