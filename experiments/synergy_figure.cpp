#include "experiments/synergy_figure.h"

#include "experiments/gnuplot_figure.h"
#include "experiments/number_format.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <limits>

namespace griplab::experiments {
namespace {

/// The stage (0-3) of a hand trial's phase, -1 for settle and done.
int stage_of(const std::string& phase) {
  if (phase == "close" || phase == "squeeze") return 0;
  if (phase == "lift") return 1;
  if (phase == "transport" || phase == "hold") return 2;
  if (phase == "place" || phase == "release") return 3;
  return -1;
}

}  // namespace

std::vector<double> synergy_stage_starts_s(const std::filesystem::path& csv) {
  std::vector<double> starts(4, std::numeric_limits<double>::quiet_NaN());
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos) continue;
    const auto next = line.find(',', comma + 1);
    const int stage = stage_of(line.substr(comma + 1, next - comma - 1));
    const auto t = parse_number(line.substr(0, comma));
    if (stage >= 0 && t && !(starts[static_cast<std::size_t>(stage)] <= *t)) starts[static_cast<std::size_t>(stage)] = *t;
  }
  return starts;
}

std::string synergy_overlay_plot(const std::string& title, const std::vector<std::string>& files,
                                 const std::vector<std::filesystem::path>& csvs, const std::vector<std::string>& legends,
                                 const std::vector<std::string>& columns) {
  const auto column = [&](const std::string& name) {
    return std::to_string(std::find(columns.begin(), columns.end(), name) - columns.begin() + 1);
  };
  std::string s = "set multiplot title " + gnuplot_string(title) + "\n";
  s += "set lmargin at screen 0.08\nset rmargin at screen 0.80\n";
  s += "set key outside right top vertical Left reverse spacing 1.2\n";
  s += "set grid\nset xrange [0:*]\nset autoscale xfixmax\nset ylabel \"force [N]\"\n";
  s += "set y2label \"grasp size [mm]\"\nset y2tics\nset ytics nomirror\n";
  const double top = 0.92, bottom = 0.08;
  const double height = (top - bottom) / static_cast<double>(files.size());
  const std::array<const char*, 4> names = {"1 grasp", "2 lift", "3 transport", "4 release"};
  for (std::size_t i = 0; i < files.size(); ++i) {
    const double hi = top - height * static_cast<double>(i);
    s += "set tmargin at screen " + format_number(hi - 0.03) + "\nset bmargin at screen " +
         format_number(hi - height + 0.01) + "\n";
    s += "unset arrow\nunset label\n";
    s += "set label 1 " + gnuplot_string(legends[i]) + " at graph 0.01, graph 0.92 left front\n";
    const std::vector<double> starts = synergy_stage_starts_s(csvs[i]);
    for (std::size_t k = 0; k < starts.size(); ++k) {
      if (!(starts[k] == starts[k])) continue;  // NaN: never reached
      const std::string t = format_number(starts[k]);
      s += "set arrow " + std::to_string(k + 1) + " from " + t + ", graph 0 to " + t +
           ", graph 1 nohead dashtype 3 linecolor rgb \"#555555\"\n";
      s += "set label " + std::to_string(k + 2) + " " + gnuplot_string(names[k]) + " at " + t +
           ", graph 0.06 left offset 0.3, 0 font \",9\"\n";
    }
    const bool last = i + 1 == files.size();
    s += last ? "set format x \"%g\"\nset xlabel \"time [s]\"\n" : "set format x \"\"\nunset xlabel\n";
    const std::string f = gnuplot_string(files[i]);
    const bool keyed = i == 0;
    const auto title_or_not = [&](const char* t) { return keyed ? std::string(" title \"") + t + "\"" : std::string(" notitle"); };
    s += "plot " + f + " using 1:" + column("policy_normal_N") + " with lines linewidth 1.5 linecolor rgb \"#1f77b4\"" +
         title_or_not("normal force f_n") + ", \\\n     " + f + " using 1:" + column("policy_normal_low_N") +
         " with lines dashtype 2 linewidth 1.5 linecolor rgb \"#9467bd\"" + title_or_not("low threshold") +
         ", \\\n     " + f + " using 1:" + column("policy_normal_high_N") +
         " with lines dashtype 2 linewidth 1.5 linecolor rgb \"#e6b800\"" + title_or_not("high threshold") +
         ", \\\n     " + f + " using 1:" + column("policy_tangential_N") +
         " with lines linewidth 1.5 linecolor rgb \"#2ca02c\"" + title_or_not("tangential load f_t") + ", \\\n     " +
         f + " using 1:($" + column("policy_grasp_size_m") + "*1000) axes x1y2 with lines linewidth 1.5 linecolor rgb \"#d62728\"" +
         title_or_not("grasp size") + "\n";
  }
  s += "unset arrow\nunset label\nunset multiplot\n";
  return s;
}

}  // namespace griplab::experiments
