// league.md (experiments/league_report.h) from a hand-made store: counts, the slip/drop split,
// family blocks, the pairwise Newcombe interval and the figure's data.

#include "experiments/league_report.h"

#include "experiments/pinch_trial.h"
#include "experiments/statistics.h"
#include "test_files.h"

#include <gtest/gtest.h>

namespace griplab::experiments {
namespace {

using engine::Outcome;

TrialRow row(std::uint64_t trial, const std::string& policy, const std::string& card, Outcome outcome,
             double slip_mm = 0.0) {
  TrialRow r;
  r.trial = trial;
  r.object = card;
  r.policy = policy;
  r.parameters = {{"object.card", true, 0.0, card}};
  r.outcome = outcome;
  r.metrics.slipped = outcome == Outcome::slipped;
  r.metrics.damaged = outcome == Outcome::damaged;
  r.metrics.slip_mm = slip_mm;
  r.metrics.final_grip_N = 1.0;
  r.metrics.peak_contact_N = 2.0;
  r.metrics.measures = {0.5 + 0.1 * static_cast<double>(trial % 3)};
  if (outcome == Outcome::invalid) r.metrics.invalid_reason = "exploded";
  return r;
}

TEST(LeagueReport, RowsFamiliesAndPairs) {
  const test::TempDir dir;
  StoreMeta meta;
  meta.experiment = "league_test";
  meta.trial_count = 8;
  meta.parameter_keys = {"object.card"};
  meta.swept_keys = {"object.card"};
  meta.measure_keys = {kGraspTimeKey};
  {
    ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, meta);
    // Policy a: 3 held, 1 slid 5 mm (a slip); b: 1 held, 1 dropped (40 mm), 1 damaged, 1 invalid.
    store.insert(row(0, "a", "egg", Outcome::held));
    store.insert(row(1, "a", "egg", Outcome::held));
    store.insert(row(2, "a", "ycb_plum", Outcome::held));
    store.insert(row(3, "a", "ycb_plum", Outcome::slipped, 5.0));
    store.insert(row(4, "b", "egg", Outcome::held));
    store.insert(row(5, "b", "egg", Outcome::slipped, 40.0));
    store.insert(row(6, "b", "ycb_plum", Outcome::damaged));
    store.insert(row(7, "b", "ycb_plum", Outcome::invalid));
    store.commit();
  }
  const ResultStore store = ResultStore::open(dir.path() / ResultStore::kFileName);
  const std::string md = league_markdown(store, {{"fragile", {"egg"}}});
  EXPECT_NE(md.find("| a | 4 | 0 | 75.0 % [30.1, 95.4] | 25.0 % [4.6, 69.9] | 0.0 % [0.0, 49.0] | 0.0 % [0.0, 49.0] |"),
            std::string::npos)
      << md;
  // b's invalid trial counts as a failure.
  EXPECT_NE(md.find("| b | 4 | 1 | 25.0 % [4.6, 69.9] | 0.0 % [0.0, 49.0] | 25.0 % [4.6, 69.9] | 25.0 % [4.6, 69.9] |"),
            std::string::npos)
      << md;
  // Family blocks: egg is fragile, the plum falls in "other".
  EXPECT_NE(md.find("| policy | fragile | other |"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | 2 / 2 = 100.0 % | 1 / 2 = 50.0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 1 / 2 = 50.0 % | 0 / 2 = 0.0 % |"), std::string::npos) << md;
  // Pairwise: 3/4 - 1/4 by Newcombe.
  const ProportionDifference d = proportion_difference(3, 4, 1, 4);
  std::ostringstream pair;
  pair << std::fixed << std::setprecision(1) << "| a - b | " << 100.0 * d.difference << " | [" << 100.0 * d.ci.lo
       << ", " << 100.0 * d.ci.hi << "] |";
  EXPECT_NE(md.find(pair.str()), std::string::npos) << md;
  // Grasp time: the median of a's 0.5, 0.6, 0.7, 0.5.
  EXPECT_NE(md.find("| 0.55 |"), std::string::npos) << md;

  const LeagueFiles files = write_league(store, {{"fragile", {"egg"}}}, dir.path(), "");
  EXPECT_EQ(test::read_file(files.markdown), md);
  const std::string data = test::read_file(dir.path() / "plots" / "league.dat");
  EXPECT_NE(data.find("\"fragile\" 1 0.5\n"), std::string::npos) << data;
  EXPECT_NE(data.find("\"other\" 0.5 0\n"), std::string::npos) << data;
}

}  // namespace
}  // namespace griplab::experiments
