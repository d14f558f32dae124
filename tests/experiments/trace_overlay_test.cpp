// experiments/trace_overlay.cpp: the overlaid force traces of chosen trials. The traced trials
// are re-simulated, so their rows must be the sweep's rows and the sweep's outputs must stay
// as they were.

#include "experiments/trace_overlay.h"

#include "engine/input_error.h"
#include "experiments/number_format.h"
#include "experiments/sweep_runner.h"
#include "experiments/trace_writer.h"
#include "tests/experiments/test_files.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;

using test::read_file;
using test::TempDir;

/// The smoke experiment cut to the tomato at K_L = 0.3 (drops it) and 1.3 (holds it).
Experiment two_smoke_trials() {
  return Experiment(load_experiment(find_experiment("smoke"),
                                    {"object.card=tomato", "policy.K_L=[0.3, 1.3]"}));
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, separator);) fields.push_back(field);
  return fields;
}

/// trials.csv (no quoted fields in these runs) as trial index -> column name -> text.
std::map<std::uint64_t, std::map<std::string, std::string>> read_trials_csv(const fs::path& file) {
  std::stringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line, ',');
  std::map<std::uint64_t, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split(line, ',');
    std::map<std::string, std::string>& row = rows[std::stoull(fields.at(0))];
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
  }
  return rows;
}

/// Every file under `dir` except traces/ and plots/traces.*, with its content.
std::map<fs::path, std::string> sweep_outputs(const fs::path& dir) {
  std::map<fs::path, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const fs::path relative = fs::relative(entry.path(), dir);
    const bool trace = *relative.begin() == "traces" || relative.stem() == "traces";
    if (entry.is_regular_file() && !trace) files[relative] = read_file(entry.path());
  }
  return files;
}

TEST(TraceLegend, NamesTheGroupAndTheOutcome) {
  TrialRow row;
  row.trial = 12;
  row.object = "tomato";
  row.policy = "load_grip_filter";
  row.outcome = engine::Outcome::slipped;
  row.parameters = {{"object.card", true, 0.0, "tomato"},
                    {"policy.K_L", false, 0.5, ""},
                    {"object.mass_kg", false, 0.151, ""}};  // drawn, not swept: not named
  EXPECT_EQ(trace_legend(row, {"object.card", "policy.K_L"}),
            "trial 12: tomato load_grip_filter K_L=0.5 (slipped)");
  row.parameters = {{"grip.initial_N", false, 1.084, ""}, {"policy.name", true, 0.0, "open_loop"}};
  row.policy = "open_loop";
  row.outcome = engine::Outcome::held;
  EXPECT_EQ(trace_legend(row, {"grip.initial_N", "policy.name"}),
            "trial 12: open_loop initial_N=1.084 (held)");
}

TEST(TraceOverlay, RefusesTrialsOutOfRangeOrGivenTwice) {
  const Experiment e = two_smoke_trials();
  const TempDir dir;
  EXPECT_THROW((void)write_trace_overlay(e, {0, 2}, dir.path()), InputError);
  EXPECT_THROW((void)write_trace_overlay(e, {1, 1}, dir.path()), InputError);
  EXPECT_FALSE(fs::exists(dir.path() / "traces"));  // checked before anything is simulated
}

// A hand overlay has one panel per trial: more than twelve are refused, before any trial runs.
TEST(TraceOverlay, RefusesMoreHandPanelsThanOneFigureHolds) {
  const Experiment e(load_experiment(fs::path(GRIPLAB_SOURCE_DIR) / "experiments/tdg_rotational_slip.toml", {}));
  const TempDir dir;
  std::vector<std::uint64_t> thirteen;
  for (std::uint64_t t = 0; t < 13; ++t) thirteen.push_back(t);
  try {
    (void)write_trace_overlay(e, thirteen, dir.path());
    FAIL() << "13 panels accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("at most 12"), std::string::npos) << err.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "traces"));
}

TEST(TraceOverlay, TracedTrialsAreTheSweepsTrialsAndLeaveItsOutputsAlone) {
  const Experiment e = two_smoke_trials();
  const TempDir dir;
  RunOptions run;
  run.out_dir = dir.path() / "run";
  run.jobs = 2;
  run.quiet = true;
  run.experiment_text = e.file().text;
  (void)run_sweep(e, run);
  const auto before = sweep_outputs(run.out_dir);

  const TraceOverlayResult r = write_trace_overlay(e, {1, 0}, run.out_dir, {.jobs = 2});
  EXPECT_EQ(sweep_outputs(run.out_dir), before);  // trials.csv, summaries, the other plots

  const auto csv = read_trials_csv(run.out_dir / "trials.csv");
  const std::string script = read_file(run.out_dir / "plots" / "traces.gp");
  ASSERT_EQ(r.rows.size(), 2u);
  ASSERT_EQ(r.csvs.size(), 2u);
  // A trace samples every 1/trace_rate_Hz; the trial's end may fall between two samples.
  const double trace_period_s = 1.0 / TrialProtocol{}.trace_rate_Hz;
  constexpr double kGripChangeWithinOneSample_N = 0.01;
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const TrialRow& row = r.rows[i];
    EXPECT_EQ(row.trial, i == 0 ? 1u : 0u);  // in the order asked for
    const auto& stored = csv.at(row.trial);
    EXPECT_EQ(std::string(engine::to_string(row.outcome)), stored.at("outcome"));
    EXPECT_EQ(format_number(row.metrics.peak_grip_N), stored.at("peak_grip_N"));
    EXPECT_EQ(format_number(row.metrics.final_grip_N), stored.at("final_grip_N"));
    EXPECT_EQ(format_number(row.metrics.slip_mm), stored.at("slip_mm"));
    // The legend names the stored outcome.
    EXPECT_NE(script.find(gnuplot_string(trace_legend(row, e.swept_keys()))), std::string::npos);
    EXPECT_NE(trace_legend(row, e.swept_keys()).find("(" + stored.at("outcome") + ")"),
              std::string::npos);

    // The time series ends where the trial ended, at the trial's final grip.
    EXPECT_EQ(r.csvs[i], run.out_dir / "traces" / ("trial-" + std::to_string(row.trial) + ".csv"));
    std::stringstream trace(read_file(r.csvs[i]));
    std::string line;
    std::string last;
    std::getline(trace, line);
    EXPECT_EQ(split(line, ',').size(), kTraceColumns.size());
    while (std::getline(trace, line)) last = line;
    const std::vector<std::string> end = split(last, ',');
    ASSERT_EQ(end.size(), kTraceColumns.size());
    const auto column = [&](std::string_view name) {
      return std::stod(end[static_cast<std::size_t>(trace_column(name) - 1)]);
    };
    EXPECT_NEAR(column("t_s"), row.metrics.sim_s, trace_period_s);
    EXPECT_NEAR(0.5 * (column("pad0_ideal_normal_N") + column("pad1_ideal_normal_N")),
                row.metrics.final_grip_N, kGripChangeWithinOneSample_N);
  }
  EXPECT_EQ(r.script, run.out_dir / "plots" / "traces.gp");
  EXPECT_NE(script.find("\"../traces/trial-1.csv\""), std::string::npos);  // read beside plots/
  if (find_gnuplot().empty()) GTEST_SKIP() << "gnuplot is not installed";
  EXPECT_EQ(r.note, "");
  EXPECT_EQ(r.figure, run.out_dir / "plots" / "traces.svg");
  EXPECT_NE(read_file(run.out_dir / "plots" / "traces.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(read_file(run.out_dir / "plots" / "traces.png").substr(1, 3), "PNG");
}

TEST(TraceOverlay, WithoutGnuplotWritesTheScriptAndSaysSo) {
  const Experiment e = two_smoke_trials();
  const TempDir dir;
  const TraceOverlayResult r = write_trace_overlay(e, {0}, dir.path(), {.jobs = 1, .gnuplot = ""});
  EXPECT_TRUE(fs::exists(dir.path() / "traces" / "trial-0.csv"));
  EXPECT_TRUE(fs::exists(dir.path() / "plots" / "traces.gp"));
  EXPECT_FALSE(fs::exists(dir.path() / "plots" / "traces.svg"));
  EXPECT_TRUE(r.figure.empty());
  EXPECT_NE(r.note.find("gnuplot not found"), std::string::npos);
}

}  // namespace
}  // namespace griplab::experiments
