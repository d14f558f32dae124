#include "experiments/league_report.h"

#include "experiments/gnuplot_figure.h"
#include "experiments/number_format.h"
#include "experiments/pinch_trial.h"
#include "experiments/report_writers.h"
#include "experiments/statistics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

namespace griplab::experiments {
namespace {

/// Outcome counts of one policy on one set of objects.
struct Tally {
  std::uint64_t trials = 0;   ///< every trial: one that was invalid or found no grasp failed
  std::uint64_t invalid = 0;  ///< invalid or no_grasp
  std::uint64_t held = 0;
  std::uint64_t slid = 0;
  std::uint64_t dropped = 0;
  std::uint64_t damaged = 0;
  RunningStats hold_N;
  RunningStats peak_N;
  std::vector<double> grasp_times_s;

  void add(const TrialRow& row, std::optional<std::size_t> grasp_time_column) {
    ++trials;
    if (row.outcome == engine::Outcome::invalid || row.outcome == engine::Outcome::no_grasp) {
      ++invalid;
      return;
    }
    held += row.outcome == engine::Outcome::held ? 1 : 0;
    damaged += row.outcome == engine::Outcome::damaged ? 1 : 0;
    if (row.outcome == engine::Outcome::slipped) {
      (row.metrics.slip_mm > 1e3 * kDropSlip_m ? dropped : slid) += 1;
    }
    hold_N.add(row.metrics.final_grip_N);
    peak_N.add(row.metrics.peak_contact_N);
    if (grasp_time_column && *grasp_time_column < row.metrics.measures.size()) {
      const double t = row.metrics.measures[*grasp_time_column];
      if (std::isfinite(t)) grasp_times_s.push_back(t);
    }
  }
};

struct League {
  std::vector<std::string> policies;  ///< in order of first appearance
  std::vector<std::string> families;  ///< the file's, then "other" if any object is in none
  std::map<std::string, Tally> overall;
  std::map<std::pair<std::string, std::string>, Tally> by_family;
};

std::string object_of(const TrialRow& row) {
  for (const ParameterValue& p : row.parameters) {
    if (p.key == "object.card" && p.is_text) return p.text;
  }
  return row.object;
}

League tally(const ResultStore& store, const std::vector<ObjectFamily>& families) {
  League league;
  for (const ObjectFamily& f : families) league.families.push_back(f.name);
  const std::vector<std::string>& keys = store.meta().measure_keys;
  std::optional<std::size_t> grasp_time;
  if (const auto it = std::find(keys.begin(), keys.end(), kGraspTimeKey); it != keys.end()) {
    grasp_time = static_cast<std::size_t>(it - keys.begin());
  }
  store.for_each_row([&](const TrialRow& row) {
    if (std::find(league.policies.begin(), league.policies.end(), row.policy) == league.policies.end()) {
      league.policies.push_back(row.policy);
    }
    const std::string object = object_of(row);
    std::string family = "other";
    for (const ObjectFamily& f : families) {
      if (std::find(f.objects.begin(), f.objects.end(), object) != f.objects.end()) family = f.name;
    }
    if (std::find(league.families.begin(), league.families.end(), family) == league.families.end()) {
      league.families.push_back(family);
    }
    league.overall[row.policy].add(row, grasp_time);
    league.by_family[{row.policy, family}].add(row, grasp_time);
  });
  return league;
}

std::string percent(double x) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << 100.0 * x;
  return os.str();
}

/// "p % [lo, hi]" of k in n.
std::string rate(std::uint64_t k, std::uint64_t n) {
  const double p = n > 0 ? static_cast<double>(k) / static_cast<double>(n) : std::nan("");
  return rate_with_ci(p, wilson_interval(k, n));
}

std::string overall_table(const League& league) {
  std::ostringstream os;
  os << "## League\n\n| policy | trials | invalid or no grasp | success [95 % CI] | slip | drop | damage | hold normal force (N) "
        "| peak contact force (N) | grasp time, median (s) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& p : league.policies) {
    const Tally& t = league.overall.at(p);
    os << "| " << p << " | " << t.trials << " | " << t.invalid << " | " << rate(t.held, t.trials) << " | "
       << rate(t.slid, t.trials) << " | " << rate(t.dropped, t.trials) << " | " << rate(t.damaged, t.trials) << " | "
       << format_fixed(t.hold_N.mean(), 2) << " | " << format_fixed(t.peak_N.mean(), 2) << " (largest " << format_fixed(t.peak_N.max(), 2)
       << ") | " << format_fixed(median(t.grasp_times_s), 2) << " |\n";
  }
  return os.str();
}

std::string family_table(const League& league, const char* title, std::uint64_t Tally::*count) {
  std::ostringstream os;
  os << "\n## " << title << " by object family\n\n| policy |";
  for (const std::string& f : league.families) os << " " << f << " |";
  os << "\n|---|";
  for (std::size_t i = 0; i < league.families.size(); ++i) os << "---|";
  os << "\n";
  for (const std::string& p : league.policies) {
    os << "| " << p << " |";
    for (const std::string& f : league.families) {
      const auto it = league.by_family.find({p, f});
      if (it == league.by_family.end() || it->second.trials == 0) {
        os << " – |";
        continue;
      }
      const Tally& t = it->second;
      os << " " << t.*count << " / " << t.trials << " = "
         << percent(static_cast<double>(t.*count) / static_cast<double>(t.trials)) << " % |";
    }
    os << "\n";
  }
  return os.str();
}

std::string pairwise_table(const League& league) {
  std::ostringstream os;
  os << "\n## Pairwise\n\nSuccess of the first minus the second, Newcombe's 95 % interval.\n\n"
        "| policies | difference (pp) | 95 % CI (pp) |\n|---|---|---|\n";
  for (std::size_t i = 0; i < league.policies.size(); ++i) {
    for (std::size_t j = i + 1; j < league.policies.size(); ++j) {
      const Tally& a = league.overall.at(league.policies[i]);
      const Tally& b = league.overall.at(league.policies[j]);
      const ProportionDifference d = proportion_difference(a.held, a.trials, b.held, b.trials);
      os << "| " << league.policies[i] << " - " << league.policies[j] << " | "
         << (std::isfinite(d.difference) ? percent(d.difference) : std::string("–")) << " | [" << percent(d.ci.lo)
         << ", " << percent(d.ci.hi) << "] |\n";
    }
  }
  return os.str();
}

/// The grouped bar chart's data (a row per family, a column per policy) and script.
std::pair<std::string, std::string> league_figure(const League& league) {
  std::string data = "# success rate (held / trials) per object family (rows) and policy (columns)\n# family";
  for (const std::string& p : league.policies) data += " " + p;
  data += "\n";
  for (const std::string& f : league.families) {
    data.append(1, '"').append(f).append(1, '"');
    for (const std::string& p : league.policies) {
      const auto it = league.by_family.find({p, f});
      const bool any = it != league.by_family.end() && it->second.trials > 0;
      data += ' ';
      data += any ? format_number(static_cast<double>(it->second.held) / static_cast<double>(it->second.trials)) : "NaN";
    }
    data += "\n";
  }
  std::string plot = "plot";
  for (std::size_t i = 0; i < league.policies.size(); ++i) {
    plot += std::string(i == 0 ? " " : ", \\\n     ") + (i == 0 ? "\"league.dat\"" : "''") + " using " +
            std::to_string(i + 2) + (i == 0 ? ":xtic(1)" : "") + " title " + gnuplot_string(league.policies[i]);
  }
  plot += "\n";
  std::string script = "# griplab league: success rate per object family and policy\n"
                       "set title \"League: success rate per object family\"\n"
                       "set style data histograms\nset style histogram clustered gap 1\n"
                       "set style fill solid 0.85 border -1\n"
                       "set ylabel \"success rate (held / trials)\"\nset yrange [0:1.05]\nset grid ytics\n"
                       "set key outside right top\n";
  script += render_lines("league", plot, 1100, 600);
  return {data, script};
}

/// league.md's text for a tallied league of experiment `experiment`.
std::string league_text(const League& league, const std::string& experiment) {
  std::ostringstream os;
  os << "# League: " << experiment << "\n\n"
     << "The same objects, draws and seeds for every policy (experiment.paired_axes). Slip: slid past the "
        "object's tolerance but carried; drop: slid more than "
     << format_number(1e3 * kDropSlip_m) << " mm, out of the grasp.\n\n";
  os << overall_table(league) << family_table(league, "Success", &Tally::held)
     << family_table(league, "Damage", &Tally::damaged) << pairwise_table(league);
  return os.str();
}

}  // namespace

std::string league_markdown(const ResultStore& store, const std::vector<ObjectFamily>& families) {
  return league_text(tally(store, families), store.meta().experiment);
}

LeagueFiles write_league(const ResultStore& store, const std::vector<ObjectFamily>& families,
                         const std::filesystem::path& out_dir, const std::filesystem::path& gnuplot) {
  LeagueFiles files;
  const League league = tally(store, families);
  files.markdown = out_dir / "league.md";
  files.text = league_text(league, store.meta().experiment);
  write_file_atomically(files.markdown, files.text);
  const std::filesystem::path plots = out_dir / "plots";
  std::filesystem::create_directories(plots);
  const auto [data, script] = league_figure(league);
  write_file_atomically(plots / "league.dat", data);
  write_file_atomically(plots / "league.gp", script);
  const DrawnFigure drawn = draw_figure(gnuplot, plots, "league");
  files.figure = drawn.svg;
  files.note = drawn.note;
  return files;
}

}  // namespace griplab::experiments
