#include "tests/experiments/test_files.h"
#include "experiments/plots.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

using test::read_file;

/// 2 objects x 2 policies x K_L in {0.5, 1, 2}, 8 trials per group; success grows with K_L.
/// object.mesh is a swept text parameter (no success figure for it).
SweepSummary test_summary(const fs::path& dir) {
  StoreMeta meta;
  meta.experiment = "plot_test";
  meta.parameter_keys = {"policy.K_L", "object.mesh"};
  meta.swept_keys = {"policy.K_L", "object.mesh"};
  ResultStore store = ResultStore::create(dir / ResultStore::kFileName, meta);
  std::uint64_t trial = 0;
  std::uint64_t group = 0;
  for (const char* object : {"tomato", "egg \"boiled\""}) {
    for (const char* policy : {"lgc", "open_loop"}) {
      for (const double k_l : {2.0, 0.5, 1.0}) {
        for (int i = 0; i < 8; ++i) {
          TrialRow row;
          row.trial = trial++;
          row.group = group;
          row.object = object;
          row.policy = policy;
          row.parameters = {{"policy.K_L", false, k_l, ""}, {"object.mesh", true, 0.0, "m.obj"}};
          const bool held = i < static_cast<int>(4.0 * k_l);
          row.outcome = held ? engine::Outcome::held : (i % 2 == 0 ? engine::Outcome::slipped : engine::Outcome::damaged);
          store.insert(row);
        }
        ++group;
      }
    }
  }
  store.commit();
  meta.trial_count = trial;
  return summarize(store);
}

TEST(Plots, WritesScriptsDataAndFigures) {
  const fs::path gnuplot = find_gnuplot();
  if (gnuplot.empty()) GTEST_SKIP() << "gnuplot is not installed";
  TempDir dir;
  const SweepSummary summary = test_summary(dir.path());
  const fs::path plots = dir.path() / "plots";
  const PlotResult result = write_plots(summary, make_run_context(3, "x = 1\n"), plots);
  EXPECT_EQ(result.note, "");
  for (const char* name : {"success_vs_policy.K_L", "outcomes"}) {
    for (const char* ext : {".gp", ".dat", ".svg", ".png"}) {
      EXPECT_TRUE(fs::exists(plots / (std::string(name) + ext))) << name << ext;
    }
  }
  EXPECT_FALSE(fs::exists(plots / "success_vs_object.mesh.gp"));  // a text parameter
  EXPECT_EQ(result.scripts.size(), 2u);
  EXPECT_EQ(result.figures.size(), 4u);
  EXPECT_NE(read_file(plots / "outcomes.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(read_file(plots / "outcomes.png").substr(1, 3), "PNG");
  for (const auto& entry : fs::directory_iterator(plots)) {
    const std::string ext = entry.path().extension().string();
    EXPECT_TRUE(ext == ".gp" || ext == ".dat" || ext == ".svg" || ext == ".png") << entry.path();
  }
}

TEST(Plots, SuccessDataHasOneSortedSeriesPerLine) {
  TempDir dir;
  const SweepSummary summary = test_summary(dir.path());
  const fs::path plots = dir.path() / "plots";
  (void)write_plots(summary, make_run_context(3, ""), plots, PlotOptions{""});
  const std::string data = read_file(plots / "success_vs_policy.K_L.dat");
  EXPECT_EQ(data.rfind("# griplab figure", 0), 0u);  // starts with the context block
  // Series are separated by two blank lines (gnuplot's `index`); K_L ascending within each.
  const std::size_t first = data.find("# series 0: tomato / lgc / object.mesh=m.obj\n");
  ASSERT_NE(first, std::string::npos) << data;
  EXPECT_NE(data.find("\n\n\n# series 3: egg \"boiled\" / open_loop"), std::string::npos);
  const std::string block = data.substr(first, data.find("\n\n", first) - first);
  EXPECT_NE(block.find("\n0.5 0.25 "), std::string::npos) << block;
  EXPECT_LT(block.find("\n0.5 "), block.find("\n1 0.5 "));
  EXPECT_LT(block.find("\n1 0.5 "), block.find("\n2 1 "));
  const std::string script = read_file(plots / "success_vs_policy.K_L.gp");
  EXPECT_NE(script.find("index 3 using 1:2:3:4 with yerrorlines"), std::string::npos);
  EXPECT_NE(script.find("\"egg \\\"boiled\\\" / open_loop / object.mesh=m.obj\""), std::string::npos);
}

// A map over several swept keys has more series than gnuplot's 8 default colours: each
// series still gets its own colour, dash and point combination.
TEST(Plots, EverySeriesOfACrowdedFigureHasItsOwnStyle) {
  TempDir dir;
  StoreMeta meta;
  meta.experiment = "crowded";
  meta.parameter_keys = {"policy.K_L", "object.mu"};
  meta.swept_keys = {"policy.K_L", "object.mu"};
  ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, meta);
  constexpr int kSeries = 20;
  std::uint64_t trial = 0;
  for (int series = 0; series < kSeries; ++series) {
    for (const double k_l : {0.5, 1.0}) {
      TrialRow row;
      row.trial = trial;
      row.group = trial++;
      row.object = "tomato";
      row.policy = "lgc";
      row.parameters = {{"policy.K_L", false, k_l, ""}, {"object.mu", false, 0.1 * series, ""}};
      row.outcome = engine::Outcome::held;
      store.insert(row);
    }
  }
  store.commit();
  const fs::path plots = dir.path() / "plots";
  write_plots(summarize(store), make_run_context(3, ""), plots, PlotOptions{"/nonexistent/gnuplot"});
  const std::string script = read_file(plots / "success_vs_policy.K_L.gp");
  std::set<std::string> styles;
  int found = 0;
  for (std::size_t at = script.find("with yerrorlines "); at != std::string::npos;
       at = script.find("with yerrorlines ", at + 1)) {
    const std::size_t begin = at + std::string("with yerrorlines ").size();
    styles.insert(script.substr(begin, script.find(" title ", begin) - begin));
    ++found;
  }
  EXPECT_EQ(found, 2 * kSeries);  // the script plots once for the SVG, once for the PNG
  EXPECT_EQ(styles.size(), static_cast<std::size_t>(kSeries));
  EXPECT_NE(script.find("index 0 using 1:2:3:4 with yerrorlines linecolor 1 dashtype 1 pointtype 7"),
            std::string::npos) << script;
  EXPECT_NE(script.find("index 8 using 1:2:3:4 with yerrorlines linecolor 1 dashtype 2 pointtype 5"),
            std::string::npos) << script;
}

TEST(Plots, WithoutGnuplotWritesScriptsAndSaysSoOnce) {
  TempDir dir;
  const SweepSummary summary = test_summary(dir.path());
  const fs::path plots = dir.path() / "plots";
  const PlotResult result =
      write_plots(summary, make_run_context(3, ""), plots, PlotOptions{"/nonexistent/gnuplot"});
  EXPECT_NE(result.note.find("gnuplot not found"), std::string::npos);
  EXPECT_EQ(result.note.find('\n'), std::string::npos);
  EXPECT_TRUE(result.figures.empty());
  EXPECT_TRUE(fs::exists(plots / "outcomes.gp"));
  EXPECT_TRUE(fs::exists(plots / "outcomes.dat"));
  EXPECT_FALSE(fs::exists(plots / "outcomes.svg"));
}

TEST(Plots, EmptySweepStillRenders) {
  const fs::path gnuplot = find_gnuplot();
  if (gnuplot.empty()) GTEST_SKIP() << "gnuplot is not installed";
  TempDir dir;
  StoreMeta meta;
  meta.experiment = "empty";
  const ResultStore store = ResultStore::create(dir.path() / ResultStore::kFileName, meta);
  const PlotResult result = write_plots(summarize(store), make_run_context(0, ""), dir.path() / "plots");
  EXPECT_EQ(result.note, "");
  EXPECT_TRUE(fs::exists(dir.path() / "plots" / "outcomes.svg"));
}

}  // namespace
}  // namespace griplab::experiments
