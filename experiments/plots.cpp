#include "experiments/plots.h"

#include "experiments/number_format.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

namespace griplab::experiments {
namespace {

namespace fs = std::filesystem;

/// A figure's files: the data and script we write, the images gnuplot renders.
struct Figure {
  std::string name;    ///< file stem
  std::string data;    ///< contents of NAME.dat
  std::string script;  ///< contents of NAME.gp
};

/// A label that gnuplot reads back as one data column.
std::string data_label(std::string_view text) {
  std::string out = "\"";
  for (const char ch : text) out += (ch == '"' || ch == '\n' || ch == '\r') ? '\'' : ch;
  return out + "\"";
}

/// A file-name-safe version of a dotted key: "policy.K_L" stays, "a b/c" becomes "a_b_c".
std::string file_stem(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    const bool safe = std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-';
    out += safe ? ch : '_';
  }
  return out;
}

/// "tomato / lgc / object.mu=0.5": a group's key, leaving out swept parameter `skip`.
std::string series_label(const GroupSummary& g, const StoreMeta& meta, std::size_t skip) {
  std::string label = g.object + " / " + g.policy;
  for (std::size_t i = 0; i < g.swept.size(); ++i) {
    if (i != skip) label += " / " + meta.swept_keys[i] + "=" + parameter_text(g.swept[i]);
  }
  return label;
}

std::string header(const SweepSummary& summary, const RunContext& context) {
  return "# griplab figure of experiment \"" + summary.meta.experiment + "\"\n" +
         context_comment(context, "# ", /*with_experiment=*/false);
}

/// Line colour, dash and point of series `s`: gnuplot's 8 default colours, then the next
/// dash type and point shape each time the colours wrap, so every series of a crowded figure
/// (a map over several swept keys) stays distinguishable.
std::string series_style(std::size_t s) {
  static constexpr std::array<int, 5> kPointTypes = {7, 5, 9, 13, 11};  // disc, square, triangles, diamond
  const std::size_t round = s / 8;
  return "linecolor " + std::to_string(s % 8 + 1) + " dashtype " + std::to_string(round % 5 + 1) +
         " pointtype " + std::to_string(kPointTypes[round % kPointTypes.size()]);
}

/// success_vs_KEY for swept parameter `k`, or nothing if it is not numeric with >= 2 values.
std::optional<Figure> success_figure(const SweepSummary& summary, const RunContext& context,
                                     std::size_t k) {
  const StoreMeta& meta = summary.meta;
  std::set<double> values;
  for (const GroupSummary& g : summary.groups) {
    if (g.swept[k].is_text) return std::nullopt;
    values.insert(g.swept[k].number);
  }
  if (values.size() < 2) return std::nullopt;

  // Series in order of first appearance; points sorted by x.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const GroupSummary*>> series;
  for (const GroupSummary& g : summary.groups) {
    const std::string label = series_label(g, meta, k);
    auto [it, inserted] = series.try_emplace(label);
    if (inserted) order.push_back(label);
    it->second.push_back(&g);
  }
  const std::string& key = meta.swept_keys[k];
  Figure figure;
  figure.name = "success_vs_" + file_stem(key);
  figure.data = header(summary, context) +
                "# columns: " + key + ", success rate, 95 % Wilson lo, hi, trials, held\n";
  std::string plot = "plot";
  for (std::size_t s = 0; s < order.size(); ++s) {
    std::vector<const GroupSummary*>& points = series[order[s]];
    std::stable_sort(points.begin(), points.end(), [k](const GroupSummary* a, const GroupSummary* b) {
      return a->swept[k].number < b->swept[k].number;
    });
    figure.data += "\n\n# series " + std::to_string(s) + ": " + order[s] + "\n";
    for (const GroupSummary* g : points) {
      if (g->trials == 0) continue;
      const Interval ci = g->success_ci95();
      figure.data += format_number(g->swept[k].number) + " " + format_number(g->success_rate()) +
                     " " + format_number(ci.lo) + " " + format_number(ci.hi) + " " +
                     std::to_string(g->trials) + " " + std::to_string(g->held) + "\n";
    }
    plot += std::string(s == 0 ? " " : ", \\\n     ") + gnuplot_string(figure.name + ".dat") + " index " +
            std::to_string(s) + " using 1:2:3:4 with yerrorlines " + series_style(s) + " title " +
            gnuplot_string(order[s]);
  }
  plot += "\n";
  figure.script = header(summary, context) + "set title " +
                  gnuplot_string(meta.experiment + ": success rate against " + key) + "\n" +
                  "set xlabel " + gnuplot_string(key) + "\n" +
                  "set ylabel \"success rate (held / trials), 95 % Wilson interval\"\n" +
                  "set yrange [-0.02:1.02]\nset grid\nset key below\n";
  figure.script += render_lines(figure.name, plot, 1000, 600);
  return figure;
}

/// outcomes: one stacked bar per group.
Figure outcome_figure(const SweepSummary& summary, const RunContext& context) {
  Figure figure;
  figure.name = "outcomes";
  figure.data = header(summary, context) + "# columns: group, held, slipped, damaged, invalid, no_grasp\n";
  for (const GroupSummary& g : summary.groups) {
    figure.data += data_label(series_label(g, summary.meta, g.swept.size())) + " " +
                   std::to_string(g.held) + " " + std::to_string(g.slipped) + " " +
                   std::to_string(g.damaged) + " " + std::to_string(g.invalid) + " " +
                   std::to_string(g.no_grasp) + "\n";
  }
  const std::string data = gnuplot_string(figure.name + ".dat");
  std::string plot;
  if (summary.groups.empty()) {
    plot = "set label 1 \"no trials\" at graph 0.5, graph 0.5 center\nplot [0:1] [0:1] NaN notitle\n";
  } else {
    plot = "plot " + data + " using 2:xtic(1) title \"held\" linecolor rgb \"#2ca02c\", \\\n" +
           "     '' using 3 title \"slipped\" linecolor rgb \"#ff7f0e\", \\\n" +
           "     '' using 4 title \"damaged\" linecolor rgb \"#d62728\", \\\n" +
           "     '' using 5 title \"invalid\" linecolor rgb \"#7f7f7f\", \\\n" +
           "     '' using 6 title \"no grasp\" linecolor rgb \"#9467bd\"\n";
  }
  figure.script = header(summary, context) + "set title " +
                  gnuplot_string(summary.meta.experiment + ": outcomes per group") + "\n" +
                  "set style data histograms\nset style histogram rowstacked\n"
                  "set style fill solid 0.85 border -1\nset boxwidth 0.8\n"
                  "set xtics rotate by -45 scale 0 font \",9\"\nset ylabel \"trials\"\n"
                  "set yrange [0:*]\nset grid ytics\nset key outside right top\n";
  const int width = std::clamp(300 + 24 * static_cast<int>(summary.groups.size()), 900, 4000);
  figure.script += render_lines(figure.name, plot, width, 650);
  return figure;
}

}  // namespace

PlotResult write_plots(const SweepSummary& summary, const RunContext& context,
                       const fs::path& plots_dir, const PlotOptions& options) {
  std::error_code error;
  fs::create_directories(plots_dir, error);
  if (error) {
    throw std::runtime_error(plots_dir.string() + ": cannot create directory: " + error.message());
  }
  std::vector<Figure> figures;
  for (std::size_t k = 0; k < summary.meta.swept_keys.size(); ++k) {
    if (auto figure = success_figure(summary, context, k)) figures.push_back(std::move(*figure));
  }
  figures.push_back(outcome_figure(summary, context));

  PlotResult result;
  for (const Figure& figure : figures) {
    write_file_atomically(plots_dir / (figure.name + ".dat"), figure.data);
    write_file_atomically(plots_dir / (figure.name + ".gp"), figure.script);
    result.scripts.push_back(plots_dir / (figure.name + ".gp"));
  }
  if (!can_run_gnuplot(options.gnuplot)) {
    result.note = "gnuplot not found: wrote the plot scripts and data to " + plots_dir.string() +
                  " (render them there with `gnuplot NAME.gp`)";
    return result;
  }
  for (const Figure& figure : figures) {
    const std::string problem = render_figure(options.gnuplot, plots_dir, figure.name);
    if (!problem.empty()) {
      if (result.note.empty()) result.note = problem;
      continue;
    }
    result.figures.push_back(plots_dir / (figure.name + ".svg"));
    result.figures.push_back(plots_dir / (figure.name + ".png"));
  }
  return result;
}

}  // namespace griplab::experiments
