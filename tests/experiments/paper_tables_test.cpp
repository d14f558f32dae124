// experiments/paper_tables.h: the LGC Table I layout from hand-made group tallies.

#include "experiments/paper_tables.h"

#include "engine/input_error.h"

#include <gtest/gtest.h>

namespace griplab::experiments {
namespace {

GroupSummary group(const std::string& object, double k, std::uint64_t slip, std::uint64_t safe,
                   std::uint64_t damage) {
  GroupSummary g;
  g.object = object;
  g.swept = {ParameterValue{"policy.K_L", false, k, ""}};
  g.slipped = slip;
  g.held = safe;
  g.damaged = damage;
  g.trials = slip + safe + damage;
  return g;
}

SweepSummary table_one_like() {
  SweepSummary s;
  s.meta.swept_keys = {"policy.K_L"};
  // K_L:     0.5 all slip | 1.0, 1.2 all safe | 1.4 muffin damaged 4/5 | 1.6 mixed
  for (const auto& [k, muffin_slip, muffin_safe, muffin_damage] :
       {std::tuple{0.5, 5, 0, 0}, std::tuple{1.0, 0, 5, 0}, std::tuple{1.2, 0, 5, 0},
        std::tuple{1.4, 0, 1, 4}, std::tuple{1.6, 1, 2, 2}}) {
    s.groups.push_back(group("muffin", k, muffin_slip, muffin_safe, muffin_damage));
    s.groups.push_back(group("egg", k, k < 0.9 ? 5 : 0, k < 0.9 ? 0 : 5, 0));
  }
  return s;
}

TEST(PaperTables, BandsMergeEqualResultsAndNameTheDamagedObjects) {
  const std::string md = paper_table_markdown(table_one_like(), PaperTable::bands, "policy.K_L");
  EXPECT_NE(md.find("| 0.5 | all slip |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1-1.2 | all safe |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1.4 | muffin damage |"), std::string::npos) << md;
  // 2 of 5 damaged is not "most": the muffin at 1.6 is mixed.
  EXPECT_NE(md.find("| 1.6 | mixed |"), std::string::npos) << md;
  // Counts per value and object, slip / safe / damage.
  EXPECT_NE(md.find("| 1.4 | 0 / 1 / 4 | 0 / 5 / 0 |"), std::string::npos) << md;
}

TEST(PaperTables, NoneIsEmptyAndTheKeyMustBeSwept) {
  EXPECT_TRUE(paper_table_markdown(table_one_like(), PaperTable::none, "policy.K_L").empty());
  EXPECT_THROW((void)paper_table_markdown(table_one_like(), PaperTable::bands, "object.mu"),
               InputError);
}

}  // namespace
}  // namespace griplab::experiments
