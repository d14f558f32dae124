#include "experiments/trace_overlay.h"

#include "engine/input_error.h"
#include "experiments/number_format.h"
#include "experiments/report_writers.h"
#include "experiments/synergy_figure.h"
#include "experiments/trace_writer.h"
#include "policies/tactile_synergy.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <exception>
#include <thread>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;

/// Distinct colours (matplotlib's tab10), one per trial, repeating after ten.
constexpr std::array<const char*, 10> kTrialColours = {
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

bool names_object(const std::string& key) { return key == "object.card" || key == "object.mesh"; }

/// Runs `work(i)` for i in [0, count) on up to `jobs` threads; rethrows the first exception
/// (in index order) after every thread has finished.
template <class Work>
void run_parallel(std::size_t count, unsigned jobs, const Work& work) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        work(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const auto threads =
      static_cast<unsigned>(std::min<std::size_t>(jobs == 0 ? cores : jobs, count));
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(worker);
  worker();  // the calling thread works too
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

/// The `plot` commands of the two panels (render_lines draws them once per terminal).
std::string overlay_plot(const std::string& title, const std::vector<std::string>& files,
                         const std::vector<std::string>& legends) {
  const std::string time = "using 1:" + std::to_string(trace_column("load_N"));
  const std::string desired = "using 1:" + std::to_string(trace_column("desired_grip_N"));
  const std::string measured = "using 1:((column(" + std::to_string(trace_column("pad0_normal_N")) +
                               ") + column(" + std::to_string(trace_column("pad1_normal_N")) +
                               ")) / 2)";
  const auto colour = [](std::size_t i) {
    return std::string(" linecolor rgb \"") + kTrialColours[i % kTrialColours.size()] + "\"";
  };
  // Fixed margins, so that both panels have the same time axis and the legends sit to the
  // right of the curves rather than over them.
  std::string s = "set multiplot title " + gnuplot_string(title) + "\n";
  s += "set lmargin at screen 0.08\nset rmargin at screen 0.64\n";
  s += "set key outside right top vertical Left reverse spacing 1.2\n";
  s += "set grid\nset xrange [0:*]\nset autoscale xfixmax\n";

  s += "set tmargin at screen 0.90\nset bmargin at screen 0.53\n";
  s += "set format x \"\"\nunset xlabel\nset ylabel \"wrist load F_L [N]\"\n";
  s += "plot";
  for (std::size_t i = 0; i < files.size(); ++i) {
    s += std::string(i == 0 ? " " : ", \\\n     ") + gnuplot_string(files[i]) + " " + time +
         " with lines linewidth 1.5" + colour(i) + " title " + gnuplot_string(legends[i]);
  }
  s += "\n";

  s += "set tmargin at screen 0.49\nset bmargin at screen 0.10\n";
  s += "set format x \"%g\"\nset xlabel \"time [s]\"\nset ylabel \"grip force [N]\"\n";
  s += "plot";
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string file = gnuplot_string(files[i]);
    s += std::string(i == 0 ? " " : ", \\\n     ") + file + " " + measured +
         " with lines linewidth 1.2" + colour(i) + " notitle, \\\n     " + file + " " + desired +
         " with lines dashtype 2 linewidth 2" + colour(i) + " notitle";
  }
  s += ", \\\n     NaN with lines dashtype 2 linewidth 2 linecolor rgb \"black\" title "
       "\"desired grip F_GP\", \\\n"
       "     NaN with lines linewidth 1.2 linecolor rgb \"black\" title "
       "\"measured grip (mean pad normal)\"\n";
  s += "unset multiplot\n";
  return s;
}

/// The most panels of one hand overlay: each is 260 px tall.
constexpr std::size_t kMaxHandOverlayPanels = 12;

/// Articulated hands (TacDexGrasp's Fig. 3): one panel per trial, stacked on one time axis,
/// each fingertip's measured normal force (solid) and its policy target (dashed) in the
/// finger's colour; a finger that never touches draws flat at zero, a target without a policy
/// draws nothing (NaN).
std::string hand_overlay_plot(const std::string& title, const std::vector<std::string>& files,
                              const std::vector<std::string>& legends, const engine::HandModel& hand) {
  const std::vector<std::string> columns = hand_trace_columns(hand);
  const auto column = [&](const std::string& name) {
    return std::to_string(std::find(columns.begin(), columns.end(), name) - columns.begin() + 1);
  };
  std::string s = "set multiplot title " + gnuplot_string(title) + "\n";
  s += "set lmargin at screen 0.08\nset rmargin at screen 0.78\n";
  s += "set key outside right top vertical Left reverse spacing 1.2\n";
  s += "set grid\nset xrange [0:*]\nset autoscale xfixmax\nset ylabel \"normal force [N]\"\n";
  const double top = 0.92, bottom = 0.08;
  const double height = (top - bottom) / static_cast<double>(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    const double hi = top - height * static_cast<double>(i);
    s += "set tmargin at screen " + format_number(hi - 0.03) + "\nset bmargin at screen " +
         format_number(hi - height + 0.01) + "\n";
    s += "set label 1 " + gnuplot_string(legends[i]) + " at graph 0.01, graph 0.92 left front\n";
    const bool last = i + 1 == files.size();
    s += last ? "set format x \"%g\"\nset xlabel \"time [s]\"\n" : "set format x \"\"\nunset xlabel\n";
    s += "plot";
    std::size_t colour = 0;
    for (const engine::FingerSpec& f : hand.card.fingers) {
      const std::string lc = " linecolor rgb \"" + std::string(kTrialColours[colour++ % kTrialColours.size()]) + "\"";
      const std::string file = gnuplot_string(files[i]);
      const bool keyed = i == 0;
      s += std::string(colour == 1 ? " " : ", \\\n     ") + file + " using 1:" + column(f.name + "_normal_N") +
           " with lines linewidth 1.2" + lc + (keyed ? " title " + gnuplot_string(f.name + " measured") : " notitle") +
           ", \\\n     " + file + " using 1:" + column(f.name + "_target_normal_N") + " with lines dashtype 2 linewidth 2" +
           lc + (keyed ? " title " + gnuplot_string(f.name + " QP target") : " notitle");
    }
    s += "\n";
  }
  s += "unset label 1\nunset multiplot\n";
  return s;
}

}  // namespace

std::string trace_legend(const TrialRow& row, const std::vector<std::string>& swept_keys) {
  std::string label = "trial " + std::to_string(row.trial) + ":";
  if (std::any_of(swept_keys.begin(), swept_keys.end(), names_object)) label += " " + row.object;
  label += " " + row.policy;
  for (const std::string& key : swept_keys) {
    if (key == kPolicyNameKey || names_object(key)) continue;
    const auto value = std::find_if(row.parameters.begin(), row.parameters.end(),
                                    [&](const ParameterValue& p) { return p.key == key; });
    if (value == row.parameters.end()) continue;
    const auto dot = key.find('.');
    label += " " + (dot == std::string::npos ? key : key.substr(dot + 1)) + "=" +
             parameter_text(*value);
  }
  return label + " (" + std::string(engine::to_string(row.outcome)) + ")";
}

TraceOverlayResult write_trace_overlay(const Experiment& experiment,
                                       const std::vector<std::uint64_t>& trials,
                                       const fs::path& out_dir,
                                       const TraceOverlayOptions& options) {
  for (std::size_t i = 0; i < trials.size(); ++i) {
    check_trace_trial(experiment, trials[i]);
    if (std::find(trials.begin(), trials.begin() + static_cast<std::ptrdiff_t>(i), trials[i]) !=
        trials.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw InputError("--trial " + std::to_string(trials[i]) + " is given twice");
    }
  }
  const auto hand = trials.empty() ? nullptr : experiment.resolve(trials.front()).hand_model;
  if (hand && trials.size() > kMaxHandOverlayPanels) {
    throw InputError("--trial: " + std::to_string(trials.size()) + " trials of an articulated hand; one figure shows at most " +
                     std::to_string(kMaxHandOverlayPanels) + " (one panel each)");
  }
  for (const std::uint64_t t : trials) {
    if (experiment.resolve(t).hand_model != hand) {
      throw InputError("the traced trials " + index_list_text(trials) +
                       " use different hands; overlay trials of one hand");
    }
  }
  TraceOverlayResult r;
  r.rows.resize(trials.size());
  for (const std::uint64_t t : trials) {
    r.csvs.push_back(out_dir / "traces" / ("trial-" + std::to_string(t) + ".csv"));
  }
  run_parallel(trials.size(), options.jobs, [&](std::size_t i) {
    r.rows[i] = write_trace_csv(experiment, trials[i], r.csvs[i]);
  });

  const fs::path plots = out_dir / "plots";
  std::error_code error;
  fs::create_directories(plots, error);
  if (error) throw InputError(plots.string() + ": cannot create the directory: " + error.message());
  std::vector<std::string> files;
  std::vector<std::string> legends;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    files.push_back("../traces/" + r.csvs[i].filename().string());
    legends.push_back(trace_legend(r.rows[i], experiment.swept_keys()));
  }
  const std::string title = experiment.name() + ": force traces of trials " + index_list_text(trials);
  r.script = plots / "traces.gp";
  const bool synergy = hand && std::all_of(r.rows.begin(), r.rows.end(), [](const TrialRow& row) {
    return row.policy == policies::TactileSynergy::kName;
  });
  const std::string plot = synergy ? synergy_overlay_plot(title, files, r.csvs, legends, hand_trace_columns(*hand))
                           : hand  ? hand_overlay_plot(title, files, legends, *hand)
                                   : overlay_plot(title, files, legends);
  const int height = hand ? std::max(750, 260 * static_cast<int>(trials.size())) : 750;
  write_file_atomically(r.script, "# griplab " + title + "\nset datafile separator ','\n" +
                                      render_lines("traces", plot, 1200, height));
  const DrawnFigure drawn = draw_figure(options.gnuplot, plots, "traces");
  r.figure = drawn.svg;
  r.note = drawn.note;
  return r;
}

}  // namespace griplab::experiments
