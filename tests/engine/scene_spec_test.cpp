// SceneSpec::validate (engine/pinch_scene.h): every part's fields, and their combination.

#include "engine/pinch_scene.h"

#include <gtest/gtest.h>

namespace griplab::engine {
namespace {

bool mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const auto& p : problems) {
    if (p.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(SceneSpec, DefaultsAreValid) { EXPECT_TRUE(SceneSpec{}.validate().empty()); }

TEST(SceneSpec, TwistingFrictionOnElasticPadsNeedsARollingCoefficient) {
  SceneSpec s;
  s.object.rolling_friction_m = 0.0;
  const auto problems = s.validate();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(mentions(problems, "object.rolling_friction_m = 0"));
  EXPECT_TRUE(mentions(problems, "hand.pad_modulus_Pa"));
  s.hand.pad_modulus_Pa = 0.0;  // rigid pads: no Hertzian twist, nothing to lose
  EXPECT_TRUE(s.validate().empty());
}

TEST(SceneSpec, ReportsEveryBadPart) {
  SceneSpec s;
  s.world.contact_breaking_threshold_m = -1.0;
  s.hand.pad_modulus_Pa = 5.0;  // neither 0 nor a real elastomer
  s.object.contact_radius_m = 50.0;
  const auto problems = s.validate();
  EXPECT_TRUE(mentions(problems, "world.contact_breaking_threshold_m = -1"));
  EXPECT_TRUE(mentions(problems, "hand.pad_modulus_Pa = 5"));
  EXPECT_TRUE(mentions(problems, "object.contact_radius_m = 50"));
}

}  // namespace
}  // namespace griplab::engine
