#include "experiments/plots.h"

#include "experiments/number_format.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <sstream>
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

bool is_executable(const fs::path& path) {
  return !path.empty() && access(path.c_str(), X_OK) == 0 && !fs::is_directory(path);
}

/// A gnuplot double-quoted string literal.
std::string gp_string(std::string_view text) {
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += (ch == '\n' || ch == '\r') ? ' ' : ch;
  }
  return out + "\"";
}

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

/// The script lines that pick the output names (overridable with gnuplot -e) and draw `plot`
/// into the SVG, then again into the PNG.
std::string render_lines(const std::string& name, const std::string& plot, int width_px,
                         int height_px) {
  const std::string size = std::to_string(width_px) + "," + std::to_string(height_px);
  std::string s;
  s += "if (!exists(\"svg_out\")) svg_out = " + gp_string(name + ".svg") + "\n";
  s += "if (!exists(\"png_out\")) png_out = " + gp_string(name + ".png") + "\n";
  s += "set terminal svg size " + size + " dynamic font \"sans,11\"\n";
  s += "set termoption noenhanced\n";
  s += "set output svg_out\n";
  s += plot;
  s += "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n";
  s += "  set terminal pngcairo size " + size + " font \"sans,10\"\n";
  s += "} else {\n";
  s += "  set terminal png size " + size + "\n";
  s += "}\n";
  s += "set termoption noenhanced\n";
  s += "set output png_out\n";
  s += "replot\n";
  s += "set output\n";
  return s;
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
    plot += std::string(s == 0 ? " " : ", \\\n     ") + gp_string(figure.name + ".dat") + " index " +
            std::to_string(s) + " using 1:2:3:4 with yerrorlines pointtype 7 title " +
            gp_string(order[s]);
  }
  plot += "\n";
  figure.script = header(summary, context) + "set title " +
                  gp_string(meta.experiment + ": success rate against " + key) + "\n" +
                  "set xlabel " + gp_string(key) + "\n" +
                  "set ylabel \"success rate (held / trials), 95 % Wilson interval\"\n" +
                  "set yrange [-0.02:1.02]\nset grid\nset key below\n";
  figure.script += render_lines(figure.name, plot, 1000, 600);
  return figure;
}

/// outcomes: one stacked bar per group.
Figure outcome_figure(const SweepSummary& summary, const RunContext& context) {
  Figure figure;
  figure.name = "outcomes";
  figure.data = header(summary, context) + "# columns: group, held, slipped, damaged, invalid\n";
  for (const GroupSummary& g : summary.groups) {
    figure.data += data_label(series_label(g, summary.meta, g.swept.size())) + " " +
                   std::to_string(g.held) + " " + std::to_string(g.slipped) + " " +
                   std::to_string(g.damaged) + " " + std::to_string(g.invalid) + "\n";
  }
  const std::string data = gp_string(figure.name + ".dat");
  std::string plot;
  if (summary.groups.empty()) {
    plot = "set label 1 \"no trials\" at graph 0.5, graph 0.5 center\nplot [0:1] [0:1] NaN notitle\n";
  } else {
    plot = "plot " + data + " using 2:xtic(1) title \"held\" linecolor rgb \"#2ca02c\", \\\n" +
           "     '' using 3 title \"slipped\" linecolor rgb \"#ff7f0e\", \\\n" +
           "     '' using 4 title \"damaged\" linecolor rgb \"#d62728\", \\\n" +
           "     '' using 5 title \"invalid\" linecolor rgb \"#7f7f7f\"\n";
  }
  figure.script = header(summary, context) + "set title " +
                  gp_string(summary.meta.experiment + ": outcomes per group") + "\n" +
                  "set style data histograms\nset style histogram rowstacked\n"
                  "set style fill solid 0.85 border -1\nset boxwidth 0.8\n"
                  "set xtics rotate by -45 scale 0 font \",9\"\nset ylabel \"trials\"\n"
                  "set yrange [0:*]\nset grid ytics\nset key outside right top\n";
  const int width = std::clamp(300 + 24 * static_cast<int>(summary.groups.size()), 900, 4000);
  figure.script += render_lines(figure.name, plot, width, 650);
  return figure;
}

/// Runs `gnuplot NAME.gp` in `dir`, rendering to temporary names that are renamed into place
/// only on success. Returns an empty string on success, else what went wrong.
std::string render(const fs::path& gnuplot, const fs::path& dir, const std::string& name) {
  const std::string svg_part = name + ".svg.part";
  const std::string png_part = name + ".png.part";
  const std::string outputs = "svg_out='" + svg_part + "'; png_out='" + png_part + "'";
  const std::string script = name + ".gp";
  const std::string log = name + ".log";
  const pid_t pid = fork();
  if (pid < 0) return "cannot start gnuplot";
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    if (chdir(dir.c_str()) != 0) _exit(126);
    const int null_in = ::open("/dev/null", O_RDONLY);
    const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (null_in >= 0) dup2(null_in, STDIN_FILENO);
    if (log_fd >= 0) {
      dup2(log_fd, STDOUT_FILENO);
      dup2(log_fd, STDERR_FILENO);
    }
    const char* argv[] = {"gnuplot", "-e", outputs.c_str(), script.c_str(), nullptr};
    execv(gnuplot.c_str(), const_cast<char* const*>(argv));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return "cannot wait for gnuplot";
  }
  std::error_code error;
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(dir / svg_part) &&
                  fs::exists(dir / png_part);
  if (!ok) {
    fs::remove(dir / svg_part, error);
    fs::remove(dir / png_part, error);
    return "gnuplot failed on " + (dir / script).string() + " (see " + (dir / log).string() + ")";
  }
  fs::rename(dir / svg_part, dir / (name + ".svg"), error);
  if (!error) fs::rename(dir / png_part, dir / (name + ".png"), error);
  if (error) return "cannot rename the figures of " + name + ": " + error.message();
  fs::remove(dir / log, error);
  return {};
}

}  // namespace

fs::path find_gnuplot() {
#ifdef GRIPLAB_GNUPLOT
  if (is_executable(GRIPLAB_GNUPLOT)) return GRIPLAB_GNUPLOT;
#endif
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (!dir.empty() && is_executable(fs::path(dir) / "gnuplot")) return fs::path(dir) / "gnuplot";
  }
  return {};
}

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
  if (!is_executable(options.gnuplot)) {
    result.note = "gnuplot not found: wrote the plot scripts and data to " + plots_dir.string() +
                  " (render them there with `gnuplot NAME.gp`)";
    return result;
  }
  for (const Figure& figure : figures) {
    const std::string problem = render(options.gnuplot, plots_dir, figure.name);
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
