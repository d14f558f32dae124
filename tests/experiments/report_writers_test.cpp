#include "tests/experiments/test_files.h"
#include "experiments/report_writers.h"

#include "experiments/number_format.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <bit>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;
using engine::Outcome;

constexpr double kExact = 1e-12;

using test::TempDir;

using test::read_file;

/// RFC 4180 reader: rows of fields, quotes removed and doubled quotes undone.
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1);
  std::string field;
  bool quoted = false;
  rows.back().emplace_back();
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        rows.back().back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        rows.back().back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      rows.back().emplace_back();
    } else if (ch == '\n') {
      rows.emplace_back(1);
    } else {
      rows.back().back() += ch;
    }
  }
  if (rows.back().size() == 1 && rows.back().front().empty()) rows.pop_back();
  return rows;
}

StoreMeta test_meta() {
  StoreMeta meta;
  meta.experiment = "report_test";
  meta.master_seed = 11;
  meta.trial_count = 30;
  meta.parameter_keys = {"policy.K_L", "object.mu", "object.mesh"};
  meta.swept_keys = {"policy.K_L"};
  meta.experiment_text = "name = \"report_test\"\n";
  return meta;
}

TrialRow make_row(std::uint64_t trial, std::uint64_t group, const std::string& object,
                  const std::string& policy, double k_l, Outcome outcome) {
  TrialRow row;
  row.trial = trial;
  row.group = group;
  row.seed = 1000 + trial;
  row.object = object;
  row.policy = policy;
  row.parameters = {{"policy.K_L", false, k_l, ""},
                    {"object.mu", false, 0.5 + 0.01 * static_cast<double>(trial), ""},
                    {"object.mesh", true, 0.0, object + ".obj"}};
  row.outcome = outcome;
  row.metrics.slipped = outcome == Outcome::slipped;
  row.metrics.damaged = outcome == Outcome::damaged;
  row.metrics.peak_grip_N = 1.0 + 0.1 * static_cast<double>(trial);
  row.metrics.final_grip_N = 0.9;
  row.metrics.peak_contact_N = 2.0;
  row.metrics.slip_mm = outcome == Outcome::slipped ? 12.5 : 0.25;
  row.metrics.lift_mm = 100.0;
  row.metrics.sim_s = 3.0;
  if (outcome == Outcome::invalid) {
    row.metrics.invalid_reason = "NaN in \"contact\", step 12\nexploded";
    row.metrics.peak_grip_N = std::nan("");
  }
  row.wall_s = 0.5;
  return row;
}

/// Group 0: tomato/lgc/K_L=1, 7 held 2 slipped 1 invalid. Group 1: tomato/open_loop/K_L=1,
/// 3 held 5 slipped 2 damaged. Group 2: egg/lgc/K_L=2, 4 held. Trial 24 threw (no group).
/// Trials are interleaved across groups, as a real sweep may store them.
void fill(ResultStore& store) {
  std::uint64_t trial = 0;
  const auto add = [&](std::uint64_t group, const char* object, const char* policy, double k_l,
                       Outcome outcome, int count) {
    for (int i = 0; i < count; ++i) store.insert(make_row(trial++, group, object, policy, k_l, outcome));
  };
  add(1, "tomato", "open_loop", 1.0, Outcome::held, 3);
  add(0, "tomato", "lgc", 1.0, Outcome::held, 7);
  add(0, "tomato", "lgc", 1.0, Outcome::slipped, 2);
  add(1, "tomato", "open_loop", 1.0, Outcome::slipped, 5);
  add(0, "tomato", "lgc", 1.0, Outcome::invalid, 1);
  add(2, "egg", "lgc", 2.0, Outcome::held, 4);
  add(1, "tomato", "open_loop", 1.0, Outcome::damaged, 2);
  TrialRow threw;
  threw.trial = trial++;
  threw.group = kUnknownGroup;
  threw.outcome = Outcome::invalid;
  threw.metrics.invalid_reason = "exception: solver diverged";
  store.insert(threw);
  store.commit();
}

TEST(TrialsCsv, HeaderIsExactlyTheSpecColumns) {
  const std::string want =
      "trial,group,seed,object,policy,policy.K_L,object.mu,object.mesh,outcome,slipped,damaged,"
      "peak_grip_N,final_grip_N,peak_contact_N,slip_mm,lift_mm,sim_s,wall_s,invalid_reason";
  std::string header;
  for (const std::string& c : trials_csv_columns(test_meta(), WallTime::include)) {
    header += (header.empty() ? "" : ",") + c;
  }
  EXPECT_EQ(header, want);
  const auto without = trials_csv_columns(test_meta(), WallTime::omit);
  EXPECT_EQ(std::count(without.begin(), without.end(), "wall_s"), 0);
  EXPECT_EQ(without.size() + 1, trials_csv_columns(test_meta(), WallTime::include).size());
}

TEST(TrialsCsv, MeasuresFollowTheMetrics) {
  StoreMeta meta = test_meta();
  meta.measure_keys = {"hold_force_balance", "hold_cone_ratio"};
  const auto columns = trials_csv_columns(meta, WallTime::include);
  const auto sim = std::find(columns.begin(), columns.end(), "sim_s");
  ASSERT_NE(sim, columns.end());
  EXPECT_EQ(*(sim + 1), "hold_force_balance");
  EXPECT_EQ(*(sim + 2), "hold_cone_ratio");
  EXPECT_EQ(*(sim + 3), "wall_s");
  TempDir dir;
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, meta);
  TrialRow row;
  row.trial = 0;
  row.parameters = {{"policy.K_L", false, 1.0, ""}, {"object.mu", false, 0.5, ""},
                    {"object.mesh", true, 0.0, "m.obj"}};
  row.metrics.measures = {2.5e-5, 0.75};
  store.insert(row);
  store.commit();
  write_trials_csv(store, dir.path() / "trials.csv");
  const auto rows = parse_csv(read_file(dir.path() / "trials.csv"));
  ASSERT_EQ(rows.size(), 2u);
  const auto at = static_cast<std::size_t>(sim - columns.begin());
  EXPECT_EQ(rows[1][at + 1], "2.5e-05");
  EXPECT_EQ(rows[1][at + 2], "0.75");
}

TEST(TrialsCsv, RowsReadBackExactly) {
  TempDir dir;
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, test_meta());
  fill(store);
  const fs::path file = dir.path() / "trials.csv";
  write_trials_csv(store, file);
  const std::string text = read_file(file);
  EXPECT_NE(text.front(), '#');  // no comment line
  const auto rows = parse_csv(text);
  ASSERT_EQ(rows.size(), 1 + store.row_count());
  const std::vector<std::string>& header = rows[0];
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::uint64_t index = 0;
  store.for_each_row([&](const TrialRow& row) {
    const std::vector<std::string>& fields = rows[++index];
    ASSERT_EQ(fields.size(), header.size());
    EXPECT_EQ(fields[column("trial")], std::to_string(row.trial));
    EXPECT_EQ(fields[column("outcome")], engine::to_string(row.outcome));
    EXPECT_EQ(fields[column("slipped")], row.metrics.slipped ? "1" : "0");
    EXPECT_EQ(fields[column("invalid_reason")], row.metrics.invalid_reason);
    if (row.group == kUnknownGroup) {
      for (const char* empty : {"group", "seed", "object", "policy", "policy.K_L", "object.mesh"}) {
        EXPECT_EQ(fields[column(empty)], "") << empty;
      }
      return;
    }
    EXPECT_EQ(fields[column("seed")], std::to_string(row.seed));
    EXPECT_EQ(fields[column("object")], row.object);
    EXPECT_EQ(fields[column("object.mesh")], row.parameters[2].text);
    const auto mu = parse_number(fields[column("object.mu")]);
    ASSERT_TRUE(mu.has_value());
    EXPECT_EQ(std::bit_cast<std::uint64_t>(*mu), std::bit_cast<std::uint64_t>(row.parameters[1].number));
    const auto grip = parse_number(fields[column("peak_grip_N")]);
    ASSERT_TRUE(grip.has_value());
    if (std::isnan(row.metrics.peak_grip_N)) {
      EXPECT_TRUE(std::isnan(*grip));
    } else {
      EXPECT_EQ(*grip, row.metrics.peak_grip_N);
    }
  });
  // The reason with a comma, quotes and a newline is quoted as RFC 4180 asks.
  EXPECT_NE(text.find(",\"NaN in \"\"contact\"\", step 12\nexploded\"\n"), std::string::npos);
}

TEST(TrialsCsv, WithoutWallTimeDropsOnlyThatColumn) {
  TempDir dir;
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, test_meta());
  fill(store);
  write_trials_csv(store, dir.path() / "all.csv", WallTime::include);
  write_trials_csv(store, dir.path() / "nowall.csv", WallTime::omit);
  const auto all = parse_csv(read_file(dir.path() / "all.csv"));
  const auto nowall = parse_csv(read_file(dir.path() / "nowall.csv"));
  ASSERT_EQ(all.size(), nowall.size());
  const auto wall = static_cast<std::size_t>(std::find(all[0].begin(), all[0].end(), "wall_s") - all[0].begin());
  for (std::size_t r = 0; r < all.size(); ++r) {
    std::vector<std::string> expected = all[r];
    expected.erase(expected.begin() + static_cast<std::ptrdiff_t>(wall));
    EXPECT_EQ(nowall[r], expected);
  }
}

TEST(AtomicFile, TargetAppearsOnlyOnCommit) {
  TempDir dir;
  const fs::path target = dir.path() / "summary.json";
  write_file_atomically(target, "old\n");
  {
    AtomicFile file(target);
    file.stream() << "new content\n";
    file.stream().flush();
    EXPECT_EQ(read_file(target), "old\n");  // the half-written file is elsewhere
    file.commit();
  }
  EXPECT_EQ(read_file(target), "new content\n");
  {
    AtomicFile abandoned(target);
    abandoned.stream() << "never committed";
  }  // e.g. an exception while writing
  EXPECT_EQ(read_file(target), "new content\n");
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "summary.json");  // no temporary left behind
  }
  EXPECT_EQ(files, 1u);
}

TEST(AtomicFile, MissingDirectoryIsAnErrorNamingTheFile) {
  TempDir dir;
  const fs::path target = dir.path() / "missing" / "trials.csv";
  try {
    write_file_atomically(target, "x");
    FAIL() << "wrote into a missing directory";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(target.string()), std::string::npos);
  }
}

TEST(SummaryJson, StructureAndNumbers) {
  TempDir dir;
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, test_meta());
  fill(store);
  const SweepSummary summary = summarize(store);
  const RunContext context = make_run_context(11, test_meta().experiment_text);
  const fs::path file = dir.path() / "summary.json";
  write_summary_json(summary, context, file);
  const nlohmann::json root = nlohmann::json::parse(read_file(file));

  EXPECT_EQ(root["experiment"], "report_test");
  const nlohmann::json& c = root["context"];
  for (const char* key : {"griplab_version", "git_sha", "build_type", "date", "host", "experiment_file"}) {
    EXPECT_TRUE(c[key].is_string()) << key;
  }
  EXPECT_EQ(c["master_seed"], 11);
  EXPECT_EQ(c["experiment_file"], test_meta().experiment_text);
  EXPECT_EQ(c["trials_finished"], 25);
  EXPECT_EQ(c["trials_without_group"], 1);

  const nlohmann::json& groups = root["groups"];
  ASSERT_EQ(groups.size(), 3u);
  const nlohmann::json& g0 = groups[0];
  EXPECT_EQ(g0["key"], (nlohmann::json{{"object", "tomato"}, {"policy", "lgc"}, {"policy.K_L", 1.0}}));
  EXPECT_EQ(g0["trials"], 10);
  EXPECT_EQ(g0["outcomes"], (nlohmann::json{{"held", 7}, {"slipped", 2}, {"damaged", 0}, {"invalid", 1}, {"no_grasp", 0}}));
  EXPECT_NEAR(g0["success_rate"].get<double>(), 0.7, kExact);  // invalid counts as failure
  const Interval ci = wilson_interval(7, 10);
  EXPECT_NEAR(g0["success_ci95"][0].get<double>(), ci.lo, kExact);
  EXPECT_NEAR(g0["success_ci95"][1].get<double>(), ci.hi, kExact);
  const nlohmann::json& metrics = g0["metrics"];
  for (const std::string_view name : kMetricNames) {
    const nlohmann::json& m = metrics[std::string(name)];
    for (const char* stat : {"mean", "std", "min", "max"}) EXPECT_TRUE(m[stat].is_number()) << name << stat;
  }
  // The invalid trial's NaN grip is left out: trials 3..11 of group 0 are valid.
  EXPECT_NEAR(metrics["peak_grip_N"]["mean"].get<double>(), 1.0 + 0.1 * 7.0, kExact);
  EXPECT_NEAR(metrics["peak_grip_N"]["min"].get<double>(), 1.3, kExact);
  EXPECT_EQ(groups[2]["key"]["object"], "egg");
  EXPECT_EQ(groups[2]["metrics"]["slip_mm"]["std"], 0.0);

  const nlohmann::json& comparisons = root["comparisons"];
  ASSERT_EQ(comparisons.size(), 1u);  // tomato K_L=1: lgc vs open_loop; egg has one policy
  const nlohmann::json& cmp = comparisons[0];
  EXPECT_EQ(cmp["key"], (nlohmann::json{{"object", "tomato"}, {"policy.K_L", 1.0}}));
  EXPECT_EQ(cmp["policy_a"], "lgc");
  EXPECT_EQ(cmp["policy_b"], "open_loop");
  const ProportionDifference d = proportion_difference(7, 10, 3, 10);
  EXPECT_NEAR(cmp["difference"].get<double>(), 0.4, kExact);
  EXPECT_NEAR(cmp["difference_ci95"][0].get<double>(), d.ci.lo, kExact);
  EXPECT_NEAR(cmp["difference_ci95"][1].get<double>(), d.ci.hi, kExact);
}

// Experiment files choose the policy by sweeping "policy.name"; the group's policy already
// names it, so it must not enter the key the comparisons match groups on.
TEST(SummaryJson, ComparesGroupsThatSweepPolicyName) {
  TempDir dir;
  StoreMeta meta = test_meta();
  meta.parameter_keys = {"policy.name", "policy.K_L"};
  meta.swept_keys = {"policy.name", "policy.K_L"};
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, meta);
  std::uint64_t trial = 0;
  for (const char* policy : {"load_grip_filter", "proportional"}) {
    for (int i = 0; i < 4; ++i) {
      TrialRow row = make_row(trial, trial / 4, "ball", policy, 1.3,
                              i < (policy[0] == 'l' ? 3 : 1) ? Outcome::held : Outcome::slipped);
      row.parameters = {{"policy.name", true, 0.0, policy}, {"policy.K_L", false, 1.3, ""}};
      store.insert(row);
      ++trial;
    }
  }
  store.commit();
  const SweepSummary summary = summarize(store);
  EXPECT_EQ(summary.meta.swept_keys, std::vector<std::string>{"policy.K_L"});
  ASSERT_EQ(summary.groups.size(), 2u);
  ASSERT_EQ(summary.comparisons.size(), 1u);
  const PolicyComparison& c = summary.comparisons[0];
  EXPECT_EQ(summary.groups[c.group_a].policy, "load_grip_filter");
  EXPECT_EQ(summary.groups[c.group_b].policy, "proportional");
  EXPECT_NEAR(c.difference.difference, 0.5, kExact);
  const fs::path file = dir.path() / "summary.md";
  write_summary_markdown(summary, make_run_context(11, ""), file);
  const std::string text = read_file(file);
  EXPECT_NE(text.find("| ball | 1.3 | load_grip_filter | proportional | 75.0 % | 25.0 % | +50.0 pp"),
            std::string::npos) << text;
  EXPECT_EQ(text.find("| policy.name |"), std::string::npos) << text;
}

TEST(SummaryJson, EmptyStoreStillWritesValidJson) {
  TempDir dir;
  const ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, test_meta());
  write_summary_json(summarize(store), make_run_context(11, ""), dir.path() / "summary.json");
  const nlohmann::json root = nlohmann::json::parse(read_file(dir.path() / "summary.json"));
  EXPECT_TRUE(root["groups"].empty());
  EXPECT_TRUE(root["comparisons"].empty());
}

TEST(SummaryMarkdown, TablesPerObjectAndComparisons) {
  TempDir dir;
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, test_meta());
  fill(store);
  const fs::path file = dir.path() / "summary.md";
  write_summary_markdown(summarize(store), make_run_context(11, test_meta().experiment_text), file);
  const std::string text = read_file(file);
  EXPECT_EQ(text.rfind("# report_test", 0), 0u);
  EXPECT_NE(text.find("- master seed: `11`"), std::string::npos);
  EXPECT_NE(text.find("## Object `tomato`"), std::string::npos);
  EXPECT_NE(text.find("## Object `egg`"), std::string::npos);
  EXPECT_LT(text.find("## Object `tomato`"), text.find("## Object `egg`"));
  EXPECT_NE(text.find("| lgc | 1 | 10 | 7 | 2 | 0 | 1 | 70.0 %"), std::string::npos) << text;
  EXPECT_NE(text.find("## Policy comparisons"), std::string::npos);
  EXPECT_NE(text.find("| tomato | 1 | lgc | open_loop | 70.0 % | 30.0 % | +40.0 pp"), std::string::npos) << text;
  EXPECT_NE(text.find("1 trials threw"), std::string::npos);
  EXPECT_EQ(text.find("no grasp"), std::string::npos) << "the column only where a grasp stage found none";
}

TEST(SummaryMarkdown, NoGraspTrialsHaveTheirColumnCountAsFailuresAndHaveNoMetrics) {
  TempDir dir;
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, test_meta());
  for (std::uint64_t t = 0; t < 4; ++t) {
    TrialRow row = make_row(t, 0, "mug", "lgc", 1.0, t < 3 ? Outcome::held : Outcome::no_grasp);
    if (t == 3) {
      row.metrics.peak_grip_N = 1e6;  // not a measurement: must not reach the mean
      row.metrics.no_grasp = true;
      row.metrics.invalid_reason = "no grasp: every candidate collides";
    }
    store.insert(row);
  }
  store.commit();
  const SweepSummary summary = summarize(store);
  ASSERT_EQ(summary.groups.size(), 1u);
  EXPECT_EQ(summary.groups[0].no_grasp, 1u);
  EXPECT_EQ(summary.groups[0].held, 3u);
  EXPECT_DOUBLE_EQ(summary.groups[0].success_rate(), 0.75);
  EXPECT_EQ(summary.groups[0].metrics[0].count(), 3u);
  const fs::path file = dir.path() / "summary.md";
  write_summary_markdown(summary, make_run_context(11, test_meta().experiment_text), file);
  const std::string text = read_file(file);
  EXPECT_NE(text.find("| invalid | no grasp | success"), std::string::npos) << text;
  EXPECT_NE(text.find("| 4 | 3 | 0 | 0 | 0 | 1 | 75.0 %"), std::string::npos) << text;
}

}  // namespace
}  // namespace griplab::experiments
