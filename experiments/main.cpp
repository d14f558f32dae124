// griplab command line (SPEC §6): run, trace, merge, list, check.

#include "engine/input_error.h"
#include "experiments/experiment.h"
#include "experiments/experiment_file.h"
#include "experiments/hand_trial.h"
#include "experiments/mpi_runner.h"
#include "experiments/number_format.h"
#include "experiments/league_report.h"
#include "experiments/gnuplot_figure.h"
#include "experiments/paper_tables.h"
#include "experiments/release_report.h"
#include "experiments/release_watch.h"
#include "experiments/report_writers.h"
#include "experiments/result_store.h"
#include "experiments/run_context.h"
#include "experiments/snapshot.h"
#include "experiments/sweep_runner.h"
#include "experiments/trace_overlay.h"
#include "experiments/trace_writer.h"
#include "policies/policy_registry.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <climits>
#include <cstdint>
#include <optional>
#include <string_view>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {

using namespace griplab;
using namespace griplab::experiments;

// SIGINT (Ctrl-C) and SIGTERM (what Slurm and `timeout` send) both stop a run gracefully:
// no new trials, the running ones finish and are recorded, the reports are written. The exit
// code is the shell's for the signal, 128 + its number.
std::atomic<bool> g_interrupt{false};
std::atomic<int> g_signal{0};
void on_stop_signal(int signal) {
  g_signal = signal;
  g_interrupt = true;
}

constexpr int kInputErrorExit = 2;

/// "I/N" -> (I, N), both plain decimal integers with 0 <= I < N.
std::pair<std::uint64_t, std::uint64_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto i = slash == std::string::npos ? std::nullopt : parse_uint64(std::string_view(text).substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : parse_uint64(std::string_view(text).substr(slash + 1));
  if (!i || !n || *n == 0 || *i >= *n) {
    throw InputError("--shard " + text + ": expected I/N, two whole numbers with 0 <= I < N, "
                     "e.g. --shard 0/4");
  }
  return {*i, *n};
}

/// `--seed` or `--trials`: a plain decimal integer (no sign, point or exponent).
std::optional<std::uint64_t> integer_option(const std::string& flag, const std::string& text,
                                            std::uint64_t min) {
  if (text.empty()) return std::nullopt;
  const auto v = parse_uint64(text);
  if (!v || *v < min) {
    throw InputError(flag + " " + text + ": expected a whole number from " + std::to_string(min) +
                     " to 18446744073709551615");
  }
  return v;
}

void print_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (in) std::cout << in.rdbuf();
}

/// summary.md from its first table heading on: the results without the context block and
/// the resolved experiment (which `--verbose` prints too).
void print_results(const std::filesystem::path& summary_md) {
  std::ifstream in(summary_md);
  bool started = false;
  for (std::string line; std::getline(in, line);) {
    started = started || line.starts_with("## ");
    if (started) std::cout << line << "\n";
  }
}

/// Appends the experiment's paper-layout table (if it asks for one) and the release report
/// (if its trials place or hand over, release_report.h) to summary.md.
void append_paper_table(const Experiment& e, const std::filesystem::path& out_dir) {
  const std::vector<std::string> keys = e.measure_keys();
  const auto measured = [&](const std::string& key) { return std::find(keys.begin(), keys.end(), key) != keys.end(); };
  const bool releases = measured(kPlaceMeasureKeys.front()) || measured(kHandoverMeasureKeys.front());
  if (e.file().report_table == PaperTable::none && !releases) return;
  const ResultStore store = ResultStore::open(out_dir / "results.sqlite");
  // Only the bands table needs the group summary (one more pass over the store).
  std::string table = e.file().report_table == PaperTable::bands
                          ? paper_table_markdown(summarize(store), e.file().report_table, e.file().report_key)
                          : std::string();
  table += release_report_markdown(store);
  if (e.file().report_table == PaperTable::league) {
    const LeagueFiles league = write_league(store, e.file().report_families, out_dir, find_gnuplot());
    if (!league.note.empty()) std::cerr << "griplab: league figure: " << league.note << "\n";
    // summary.md carries the league's tables too, after its own (it is what a run prints).
    table += "\n" + league.text.substr(league.text.find("## "));
  }
  std::ifstream in(out_dir / "summary.md");
  std::ostringstream text;
  text << in.rdbuf() << table;
  write_file_atomically(out_dir / "summary.md", text.str());
}

/// Whether a [report] list of trials to revisit after a run (`key`: trace_trials,
/// snapshot_trials) is due now: listed, the run finished and unsharded. Says why not, and
/// passes on the line of a list that --set renumbered away; `redo` is the command that does
/// it by hand.
bool after_run_due(const std::vector<std::uint64_t>& trials, const std::string& dropped, const char* key,
                   const std::string& redo, const RunOptions& o, const RunSummary& s) {
  if (!dropped.empty() && !o.quiet) std::cerr << "griplab: " << dropped << "\n";
  if (trials.empty() || s.interrupted) return false;
  if (o.shard_count == 1) return true;
  if (!o.quiet) std::cerr << "griplab: " << key << ": not done in a shard; `" << redo << "` does it\n";
  return false;
}

/// After an unsharded, finished run: the force traces of `[report] trace_trials`
/// (experiments/trace_overlay.h). Only reads the experiment and writes traces/ and
/// plots/traces.*, so the run's other outputs are the same with and without it.
void trace_after_run(const Experiment& e, const RunOptions& o, const RunSummary& s) {
  const ExperimentFile& file = e.file();
  if (!after_run_due(file.trace_trials, file.trace_trials_dropped, "report.trace_trials",
                     "griplab trace " + e.name() + " --trial I ...", o, s)) {
    return;
  }
  const TraceOverlayResult r =
      write_trace_overlay(e, file.trace_trials, s.out_dir, {.jobs = o.jobs});
  if (o.quiet) return;
  std::cerr << "griplab: traced " << r.rows.size() << " trials -> "
            << (r.figure.empty() ? r.script : r.figure).string() << "\n";
  if (!r.note.empty()) std::cerr << "griplab: " << r.note << "\n";
}

/// After an unsharded, finished run: the stage snapshots of `[report] snapshot_trials`
/// (experiments/snapshot.h) into plots/snapshots/. Reads the experiment and writes only there.
void snapshot_after_run(const Experiment& e, const RunOptions& o, const RunSummary& s) {
  const ExperimentFile& file = e.file();
  if (!after_run_due(file.snapshot_trials, file.snapshot_trials_dropped, "report.snapshot_trials",
                     "griplab snapshot " + e.name() + " --trial I", o, s)) {
    return;
  }
  const std::filesystem::path dir = s.out_dir / "plots" / "snapshots";
  std::size_t images = 0;
  for (const std::uint64_t trial : file.snapshot_trials) images += write_stage_snapshots(e, trial, dir).images.size();
  if (!o.quiet) {
    std::cerr << "griplab: drew " << file.snapshot_trials.size() << " trials (" << images << " pictures) -> "
              << dir.string() << "\n";
  }
}

Experiment load(const std::string& name, const std::vector<std::string>& sets,
                std::optional<std::uint64_t> trials, std::optional<std::uint64_t> seed) {
  std::vector<std::string> all = sets;
  if (trials) all.push_back("experiment.trials_per_group=" + std::to_string(*trials));
  if (seed) all.push_back("experiment.seed=" + std::to_string(*seed));
  return Experiment(load_experiment(find_experiment(name), all));
}

/// One key per line: `key = default [unit]  valid: range  -- meaning`.
void print_key(const KeyInfo& k) {
  std::cout << "  " << k.key << " = " << k.default_text;
  if (!k.unit.empty()) std::cout << " [" << k.unit << "]";
  if (!k.range.empty()) std::cout << "  valid: " << k.range;
  std::cout << "  -- " << k.meaning << "\n";
}

void print_param_keys(const std::string& prefix, const std::vector<policies::ParamInfo>& fields) {
  for (const auto& f : fields) {
    print_key({prefix + f.key, format_number(f.default_value), f.unit, f.valid_range, f.description});
  }
}

void print_keys() {
  std::cout << "experiment file:\n";
  for (const KeyInfo& k : experiment_file_keys()) print_key(k);
  std::cout << "trial settings (object cards give object.* keys without the prefix):\n";
  for (const KeyInfo& k : list_trial_keys()) print_key(k);
  for (const auto& p : policies::list_policies()) {
    std::cout << "policy " << p.name << " (policy.KEY, or policy." << p.name << ".KEY):\n";
    print_param_keys("policy.", policies::policy_params(p.name));
  }
  for (const auto& c : policies::list_force_controllers()) {
    std::cout << "force controller " << c.name << ":\n";
    print_param_keys("force_controller.", policies::force_controller_params(c.name));
  }
  for (const auto& p : policies::list_hand_policies()) {
    std::cout << "hand policy " << p.name << " (policy.KEY, or policy." << p.name << ".KEY):\n";
    print_param_keys("policy.", policies::hand_policy_params(p.name));
  }
}

int list(const std::string& what) {
  const std::filesystem::path home = griplab_home();
  const auto list_dir = [](const std::filesystem::path& dir) {
    std::vector<std::string> names;
    if (std::filesystem::is_directory(dir)) {
      for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
      }
    }
    std::sort(names.begin(), names.end());
    for (const auto& n : names) std::cout << "  " << n << "\n";
  };
  if (what.empty() || what == "experiments") {
    std::cout << "experiments (" << (home / "experiments").string() << "):\n";
    list_dir(home / "experiments");
  }
  if (what.empty() || what == "objects") {
    std::cout << "objects (" << (home / "assets" / "objects").string() << "):\n";
    list_dir(home / "assets" / "objects");
  }
  if (what.empty() || what == "hands") {
    std::cout << "hands (" << (home / "assets" / "hands").string() << "), for hand.card:\n";
    list_dir(home / "assets" / "hands");
  }
  if (what.empty() || what == "policies") {
    std::cout << "policies:\n";
    for (const auto& p : policies::list_policies()) {
      std::cout << "  " << p.name << ": " << p.description << "\n";
      for (const auto& f : policies::policy_params(p.name)) {
        std::cout << "      policy." << f.key << " = " << format_number(f.default_value) << " ["
                  << f.unit << "] " << f.description << "\n";
      }
    }
    std::cout << "force controllers:\n";
    for (const auto& c : policies::list_force_controllers()) {
      std::cout << "  " << c.name << ": " << c.description << "\n";
    }
    std::cout << "hand policies (articulated hands; the default is " << kPrecomputedSqueeze
              << ", the protocol's position-controlled squeeze):\n";
    for (const auto& p : policies::list_hand_policies()) {
      std::cout << "  " << p.name << ": " << p.description << "\n";
      for (const auto& f : policies::hand_policy_params(p.name)) {
        std::cout << "      policy." << f.key << " = " << format_number(f.default_value) << " ["
                  << f.unit << "] " << f.description << "\n";
      }
    }
  }
  if (what == "keys") print_keys();
  if (!what.empty() && what != "experiments" && what != "objects" && what != "hands" &&
      what != "policies" && what != "keys") {
    throw InputError("list " + what + ": expected experiments, objects, hands, policies or keys");
  }
  return 0;
}

/// Every option and argument of every subcommand (CLI11 writes into these).
struct CliArgs {
  std::string experiment;
  std::vector<std::string> sets;
  std::string out_dir;
  std::string trials_text;
  std::string seed_text;
  unsigned jobs = 0;
  std::string shard = "0/1";
  bool resume = false;
  bool quiet = false;
  bool verbose = false;
  std::string format = "text";
  std::vector<std::uint64_t> trace_trials;
  std::uint64_t snapshot_trial = 0;
  std::vector<double> snapshot_at_s;
  bool snapshot_forces = false;
  std::vector<std::string> shard_dirs;
  std::string what;
  std::string check_file;
};

struct Subcommands {
  CLI::App* run = nullptr;
  CLI::App* trace = nullptr;
  CLI::App* snapshot = nullptr;
  CLI::App* merge = nullptr;
  CLI::App* list = nullptr;
  CLI::App* check = nullptr;
};

Subcommands add_subcommands(CLI::App& app, CliArgs& a) {
  Subcommands c;
  c.run = app.add_subcommand("run", "run an experiment's trials");
  c.run->add_option("experiment", a.experiment, "experiment file or name in experiments/")->required();
  c.run->add_option("--out", a.out_dir, "run directory (default runs/NAME)");
  c.run->add_option("--trials", a.trials_text, "trials per group");
  c.run->add_option("--seed", a.seed_text, "master seed (0 to 2^64 - 1)");
  c.run->add_option("--jobs", a.jobs, "worker threads (0 = all cores)");
  c.run->add_option("--set", a.sets, "override a value: KEY=VALUE (dotted key)");
  c.run->add_option("--shard", a.shard, "run part I of N: I/N");
  c.run->add_flag("--resume", a.resume, "finish an interrupted run in --out");
  c.run->add_flag("--quiet", a.quiet, "no progress bar, no table");
  c.run->add_flag("--verbose", a.verbose, "print the whole summary.md, context and resolved file too");
  c.run->add_option("--format", a.format, "what a run prints: text (its tables) or json (summary.json)")
      ->check(CLI::IsMember({"text", "json"}));

  c.trace = app.add_subcommand(
      "trace", "run trials and write their time series (several: overlaid in one figure)");
  c.trace->add_option("experiment", a.experiment, "experiment file or name")->required();
  c.trace->add_option("--set", a.sets, "override a value: KEY=VALUE");
  c.trace->add_option("--trial", a.trace_trials, "trial index (default 0); repeat for an overlay");
  c.trace->add_option("--out", a.out_dir, "output directory (default runs/NAME-trace)");

  c.snapshot = app.add_subcommand("snapshot", "run a trial and draw the scene at given times, or at its stages (PNG)");
  c.snapshot->add_option("experiment", a.experiment, "experiment file or name")->required();
  c.snapshot->add_option("--set", a.sets, "override a value: KEY=VALUE");
  c.snapshot->add_option("--trial", a.snapshot_trial, "trial index (default 0)");
  c.snapshot->add_option("--at", a.snapshot_at_s, "simulated times [s], comma-separated (default: the stages)")
      ->delimiter(',');
  c.snapshot->add_flag("--forces", a.snapshot_forces, "draw each fingertip's force on the object");
  c.snapshot->add_option("--out", a.out_dir, "output directory (default runs/NAME-snapshots)");

  c.merge = app.add_subcommand("merge", "merge shard run directories");
  c.merge->add_option("out_dir", a.out_dir, "merged run directory")->required();
  c.merge->add_option("shard_dirs", a.shard_dirs, "shard run directories")->required();

  c.list = app.add_subcommand("list", "list experiments, objects, hands, policies or keys");
  c.list->add_option("what", a.what, "experiments | objects | hands | policies | keys");

  c.check = app.add_subcommand("check", "validate an experiment file without running it");
  c.check->add_option("file", a.check_file, "experiment file or name")->required();
  c.check->add_option("--set", a.sets, "override a value: KEY=VALUE");

  app.add_subcommand("help", "print this help");
  const RunContext build = make_run_context(0, "");
  app.set_version_flag("--version", "griplab " + build.griplab_version + " (" + build.git_sha + ")");
  return c;
}

/// Parses the command line; an exit code when griplab should stop here (usage, help,
/// version, a usage error), nullopt to go on.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  const std::string usage = app.help();
  if (argc == 1) {
    std::cout << usage;
    return 0;
  }
  const auto is_subcommand = [&](const std::string& name) {
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->get_name() == name) return true;
    }
    return false;
  };
  if (const std::string first = argv[1]; !first.starts_with("-") && !is_subcommand(first)) {
    std::cerr << "griplab: error: unknown subcommand '" << first
              << "' (expected run, trace, merge, list, check or help)\n";
    return kInputErrorExit;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    // Usage errors (an unknown subcommand or flag, a missing argument) are input errors.
    std::cerr << "griplab: error: " << e.what() << "\n"
              << "run `griplab help` or `griplab SUBCOMMAND --help` for usage\n";
    return kInputErrorExit;
  }
  if (app.got_subcommand("help")) {
    std::cout << usage;
    return 0;
  }
  return std::nullopt;
}

int run_command(const CliArgs& a, MpiSession& mpi) {
  const auto trials = integer_option("--trials", a.trials_text, 1);
  const auto seed = integer_option("--seed", a.seed_text, 0);
  Experiment e = load(a.experiment, a.sets, trials, seed);
  RunOptions o;
  o.out_dir = a.out_dir.empty() ? std::filesystem::path("runs") / e.name() : std::filesystem::path(a.out_dir);
  o.jobs = a.jobs;
  std::tie(o.shard_index, o.shard_count) = parse_shard(a.shard);
  o.resume = a.resume;
  o.quiet = a.quiet;
  o.experiment_text = e.file().text;
  o.interrupt = &g_interrupt;
  if (!a.quiet && !mpi.is_worker()) {
    for (const std::string& line : e.mesh_lines()) std::cerr << "griplab: " << line << "\n";
  }
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  if (mpi.is_worker()) return mpi.serve_trials(e, o);
  const RunSummary s = mpi.active() ? mpi.run_sweep(e, o) : run_sweep(e, o);
  append_paper_table(e, s.out_dir);
  trace_after_run(e, o, s);
  snapshot_after_run(e, o, s);
  if (a.format == "json") {
    print_file(s.out_dir / "summary.json");
  } else if (!a.quiet) {
    if (a.verbose) {
      print_file(s.out_dir / "summary.md");
    } else {
      print_results(s.out_dir / "summary.md");
    }
    std::cerr << "griplab: " << s.finished << "/" << s.shard_trials << " trials in "
              << s.out_dir.string() << " (" << format_number(std::round(s.wall_s * 10) / 10)
              << " s)" << (s.note.empty() ? "" : "; " + s.note) << "\n";
  }
  return s.interrupted && g_signal != 0 ? 128 + g_signal.load() : s.exit_code();
}

int trace_command(const CliArgs& a) {
  Experiment e = load(a.experiment, a.sets, std::nullopt, std::nullopt);
  const std::filesystem::path dir =
      a.out_dir.empty() ? std::filesystem::path("runs") / (e.name() + "-trace") : std::filesystem::path(a.out_dir);
  const auto print_row = [](const TrialRow& row, const std::filesystem::path& csv) {
    std::cout << "trial " << row.trial << ": " << engine::to_string(row.outcome)
              << " (peak grip " << format_number(row.metrics.peak_grip_N) << " N, slip "
              << format_number(row.metrics.slip_mm) << " mm) -> " << csv.string() << "\n";
  };
  if (a.trace_trials.size() <= 1) {
    const TraceResult r = write_trace(e, a.trace_trials.empty() ? 0 : a.trace_trials[0], dir);
    print_row(r.row, r.csv);
    if (!r.note.empty()) std::cerr << "griplab: " << r.note << "\n";
    return 0;
  }
  const TraceOverlayResult r = write_trace_overlay(e, a.trace_trials, dir);
  for (std::size_t i = 0; i < r.rows.size(); ++i) print_row(r.rows[i], r.csvs[i]);
  std::cout << "overlay -> " << (r.figure.empty() ? r.script : r.figure).string() << "\n";
  if (!r.note.empty()) std::cerr << "griplab: " << r.note << "\n";
  return 0;
}

int snapshot_command(const CliArgs& a) {
  Experiment e = load(a.experiment, a.sets, std::nullopt, std::nullopt);
  const std::filesystem::path dir = a.out_dir.empty() ? std::filesystem::path("runs") / (e.name() + "-snapshots")
                                                      : std::filesystem::path(a.out_dir);
  const SnapshotOptions options{.forces = a.snapshot_forces};
  const SnapshotResult r = a.snapshot_at_s.empty() ? write_stage_snapshots(e, a.snapshot_trial, dir, options)
                                                   : write_snapshots(e, a.snapshot_trial, a.snapshot_at_s, dir, options);
  std::cout << "trial " << r.row.trial << ": " << engine::to_string(r.row.outcome) << "\n";
  for (std::size_t i = 0; i < r.images.size(); ++i) {
    const std::string when = std::isnan(r.taken_at_s[i]) ? "camera" : "t = " + format_number(std::round(1e3 * r.taken_at_s[i]) / 1e3) + " s";
    std::cout << when << " -> " << r.images[i].string() << "\n";
  }
  if (!a.snapshot_at_s.empty() && r.images.size() < a.snapshot_at_s.size()) {
    std::cerr << "griplab: the trial ended at " << format_number(r.row.metrics.sim_s) << " s, before --at "
              << format_number(a.snapshot_at_s[r.images.size()]) << "\n";
  }
  return 0;
}

int check_command(const CliArgs& a) {
  Experiment e = load(a.check_file, a.sets, std::nullopt, std::nullopt);
  std::cout << e.file().path.string() << ": ok, " << e.file().group_count() << " groups x "
            << e.file().trials_per_group << " trials = " << e.trial_count() << " trials";
  for (std::size_t i = 0; i < e.file().trace_trials.size(); ++i) {
    std::cout << (i == 0 ? "; traces trials " : ", ") << e.file().trace_trials[i];
  }
  for (std::size_t i = 0; i < e.file().snapshot_trials.size(); ++i) {
    std::cout << (i == 0 ? "; draws trials " : ", ") << e.file().snapshot_trials[i];
  }
  std::cout << "\n";
  for (const std::string& line : e.mesh_lines()) std::cout << line << "\n";
  if (!e.file().trace_trials_dropped.empty()) {
    std::cerr << "griplab: " << e.file().trace_trials_dropped << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun with several ranks, rank 0 runs the sweep and the others only run its trials
  // and print nothing (experiments/mpi_runner.h); otherwise no MPI call is made.
  MpiSession mpi(argc, argv);
  CLI::App app{"griplab: grasp-force policy experiments on Bullet", "griplab"};
  app.require_subcommand(1);
  CliArgs args;
  const Subcommands sub = add_subcommands(app, args);
  if (const auto stop = parse_command_line(app, argc, argv)) return *stop;
  if (mpi.is_worker() && !sub.run->parsed()) return 0;  // other subcommands: rank 0 alone
  try {
    if (sub.run->parsed()) return run_command(args, mpi);
    if (sub.trace->parsed()) return trace_command(args);
    if (sub.snapshot->parsed()) return snapshot_command(args);
    if (sub.merge->parsed()) {
      const std::vector<std::filesystem::path> dirs(args.shard_dirs.begin(), args.shard_dirs.end());
      print_file(merge_runs(args.out_dir, dirs).out_dir / "summary.md");
      return 0;
    }
    if (sub.list->parsed()) return list(args.what);
    if (sub.check->parsed()) return check_command(args);
  } catch (const InputError& e) {
    std::cerr << "griplab: error: " << e.what() << "\n";
    return kInputErrorExit;
  } catch (const std::exception& e) {
    std::cerr << "griplab: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
