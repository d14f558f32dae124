#include "experiments/report_writers.h"

#include "experiments/number_format.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <utility>

namespace griplab::experiments {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void fail_io(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what + ": " + std::strerror(errno));
}

/// Appends `text` as one CSV field, quoted (with doubled quotes) only when it has to be.
void append_csv_field(std::string& out, std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    out.append(text);
    return;
  }
  out += '"';
  for (const char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
}

void append_unsigned(std::string& out, std::uint64_t value) { out += std::to_string(value); }

void append_csv_row(std::string& out, const TrialRow& row, WallTime wall) {
  const bool known = row.group != kUnknownGroup;
  const engine::TrialMetrics& m = row.metrics;
  append_unsigned(out, row.trial);
  out += ',';
  if (known) append_unsigned(out, row.group);
  out += ',';
  if (known) append_unsigned(out, row.seed);
  out += ',';
  append_csv_field(out, row.object);
  out += ',';
  append_csv_field(out, row.policy);
  for (const ParameterValue& p : row.parameters) {
    out += ',';
    if (known) append_csv_field(out, parameter_text(p));
  }
  out += ',';
  out += engine::to_string(row.outcome);
  out += m.slipped ? ",1" : ",0";
  out += m.damaged ? ",1" : ",0";
  for (const double value :
       {m.peak_grip_N, m.final_grip_N, m.peak_contact_N, m.slip_mm, m.lift_mm, m.sim_s}) {
    out += ',';
    append_number(out, value);
  }
  for (const double value : m.measures) {
    out += ',';
    append_number(out, value);
  }
  if (wall == WallTime::include) {
    out += ',';
    append_number(out, row.wall_s);
  }
  out += ',';
  append_csv_field(out, m.invalid_reason);
  out += '\n';
}

double metric_value(const engine::TrialMetrics& m, std::size_t index) {
  const double values[] = {m.peak_grip_N, m.final_grip_N, m.peak_contact_N,
                           m.slip_mm,     m.lift_mm,      m.sim_s};
  static_assert(std::size(values) == kMetricNames.size());
  return values[index];
}

/// The group's key without its policy, as one comparable string (numbers by exact text).
std::string shared_key(const GroupSummary& g) {
  std::string key = g.object;
  for (const ParameterValue& p : g.swept) {
    key += '\x1f';
    key += p.is_text ? "t" : "n";
    key += parameter_text(p);
  }
  return key;
}

std::vector<PolicyComparison> compare_policies(const std::vector<GroupSummary>& groups) {
  // Group indices by shared key, in order of first appearance.
  std::vector<std::string> key_order;
  std::map<std::string, std::vector<std::size_t>> by_key;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string key = shared_key(groups[i]);
    auto [it, inserted] = by_key.try_emplace(key);
    if (inserted) key_order.push_back(key);
    bool duplicate_policy = false;
    for (const std::size_t j : it->second) duplicate_policy |= groups[j].policy == groups[i].policy;
    if (!duplicate_policy) it->second.push_back(i);
  }
  std::vector<PolicyComparison> comparisons;
  for (const std::string& key : key_order) {
    const std::vector<std::size_t>& members = by_key[key];
    for (std::size_t a = 0; a < members.size(); ++a) {
      for (std::size_t b = a + 1; b < members.size(); ++b) {
        const GroupSummary& ga = groups[members[a]];
        const GroupSummary& gb = groups[members[b]];
        comparisons.push_back({members[a], members[b],
                               proportion_difference(ga.held, ga.trials, gb.held, gb.trials)});
      }
    }
  }
  return comparisons;
}

Json parameter_json(const ParameterValue& p) { return p.is_text ? Json(p.text) : Json(p.number); }

/// {"object", ["policy",] swept params by dotted name}; a swept key named like a fixed field
/// is left out rather than overwrite it.
Json key_json(const GroupSummary& g, const StoreMeta& meta, bool with_policy) {
  Json key = Json::object();
  key["object"] = g.object;
  if (with_policy) key["policy"] = g.policy;
  for (std::size_t i = 0; i < g.swept.size(); ++i) {
    if (!key.contains(meta.swept_keys[i])) key[meta.swept_keys[i]] = parameter_json(g.swept[i]);
  }
  return key;
}

Json interval_json(const Interval& interval) { return Json::array({interval.lo, interval.hi}); }

Json context_json(const RunContext& c, const SweepSummary& s) {
  Json context = Json::object();
  context["griplab_version"] = c.griplab_version;
  context["git_sha"] = c.git_sha;
  context["build_type"] = c.build_type;
  context["date"] = c.date_utc;
  context["host"] = c.host;
  context["master_seed"] = c.master_seed;
  context["experiment_file"] = c.experiment_text;
  context["trial_count"] = s.meta.trial_count;
  context["trials_finished"] = s.trials_finished;
  context["trials_without_group"] = s.trials_without_group;
  return context;
}

/// printf into a std::string (for the fixed-precision numbers of summary.md).
template <typename... Args>
std::string format(const char* pattern, Args... args) {
  std::array<char, 128> buffer{};
  const int length = std::snprintf(buffer.data(), buffer.size(), pattern, args...);
  return {buffer.data(), static_cast<std::size_t>(std::max(0, length))};
}

std::string percent(double rate) { return std::isnan(rate) ? "–" : format("%.1f %%", 100.0 * rate); }

/// A Markdown table cell: '|' escaped, newlines flattened.
std::string cell(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '|') {
      out += "\\|";
    } else if (ch == '\n' || ch == '\r') {
      out += ' ';
    } else {
      out += ch;
    }
  }
  return out;
}

void append_table_row(std::string& out, const std::vector<std::string>& cells) {
  out += '|';
  for (const std::string& c : cells) out += ' ' + c + " |";
  out += '\n';
}

void append_table_header(std::string& out, const std::vector<std::string>& columns) {
  append_table_row(out, columns);
  out += '|';
  for (std::size_t i = 0; i < columns.size(); ++i) out += "---|";
  out += '\n';
}

}  // namespace

std::string rate_with_ci(double rate, const Interval& ci) {
  if (std::isnan(rate)) return "–";
  return format("%.1f %% [%.1f, %.1f]", 100.0 * rate, 100.0 * ci.lo, 100.0 * ci.hi);
}

// --- AtomicFile -----------------------------------------------------------------------------

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  std::string pattern = target_.string() + ".tmp-XXXXXX";
  const int fd = mkstemp(pattern.data());
  if (fd < 0) fail_io(target_, "cannot create a temporary file");
  fchmod(fd, 0644);  // mkstemp makes 0600; reports are meant to be shared
  close(fd);
  temporary_ = pattern;
  stream_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    std::filesystem::remove(temporary_);
    fail_io(target_, "cannot open a temporary file");
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicFile::commit() {
  stream_.flush();
  const bool written = static_cast<bool>(stream_);
  stream_.close();
  if (!written || stream_.fail()) fail_io(target_, "write failed");
  // Flush the data before the rename so that a crash cannot leave a complete-looking empty file.
  const int fd = ::open(temporary_.c_str(), O_RDONLY);
  if (fd < 0 || fsync(fd) != 0) {
    if (fd >= 0) close(fd);
    fail_io(target_, "cannot flush to disk");
  }
  close(fd);
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) fail_io(target_, "cannot rename");
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& target, std::string_view content) {
  AtomicFile file(target);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

// --- trials.csv -----------------------------------------------------------------------------

std::vector<std::string> trials_csv_columns(const StoreMeta& meta, WallTime wall) {
  std::vector<std::string> columns = {"trial", "group", "seed", "object", "policy"};
  columns.insert(columns.end(), meta.parameter_keys.begin(), meta.parameter_keys.end());
  for (const char* name : {"outcome", "slipped", "damaged", "peak_grip_N", "final_grip_N",
                           "peak_contact_N", "slip_mm", "lift_mm", "sim_s"}) {
    columns.emplace_back(name);
  }
  columns.insert(columns.end(), meta.measure_keys.begin(), meta.measure_keys.end());
  if (wall == WallTime::include) columns.emplace_back("wall_s");
  columns.emplace_back("invalid_reason");
  return columns;
}

void write_trials_csv(const ResultStore& store, const std::filesystem::path& file, WallTime wall) {
  AtomicFile out(file);
  std::string line;
  const std::vector<std::string> columns = trials_csv_columns(store.meta(), wall);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) line += ',';
    append_csv_field(line, columns[i]);
  }
  line += '\n';
  out.stream() << line;
  store.for_each_row([&](const TrialRow& row) {
    line.clear();
    append_csv_row(line, row, wall);
    out.stream() << line;
  });
  out.commit();
}

// --- summaries ------------------------------------------------------------------------------

double GroupSummary::success_rate() const {
  return trials == 0 ? std::nan("") : static_cast<double>(held) / static_cast<double>(trials);
}

Interval GroupSummary::success_ci95() const { return wilson_interval(held, trials); }

std::string parameter_text(const ParameterValue& value) {
  return value.is_text ? value.text : format_number(value.number);
}

SweepSummary summarize(const ResultStore& store) {
  SweepSummary summary;
  summary.meta = store.meta();
  std::erase(summary.meta.swept_keys, std::string(kPolicyNameKey));
  // Where each swept key sits in TrialRow::parameters.
  std::vector<std::size_t> swept_index;
  for (const std::string& key : summary.meta.swept_keys) {
    std::size_t i = 0;
    while (i < summary.meta.parameter_keys.size() && summary.meta.parameter_keys[i] != key) ++i;
    if (i == summary.meta.parameter_keys.size()) {
      throw std::invalid_argument("swept key \"" + key + "\" is not a parameter key");
    }
    swept_index.push_back(i);
  }
  std::map<std::uint64_t, GroupSummary> groups;
  store.for_each_row([&](const TrialRow& row) {
    ++summary.trials_finished;
    if (row.group == kUnknownGroup) {
      ++summary.trials_without_group;
      return;
    }
    auto [it, inserted] = groups.try_emplace(row.group);
    GroupSummary& g = it->second;
    if (inserted) {
      g.group = row.group;
      g.object = row.object;
      g.policy = row.policy;
      for (const std::size_t i : swept_index) g.swept.push_back(row.parameters[i]);
    }
    ++g.trials;
    switch (row.outcome) {
      case engine::Outcome::held: ++g.held; break;
      case engine::Outcome::slipped: ++g.slipped; break;
      case engine::Outcome::damaged: ++g.damaged; break;
      case engine::Outcome::invalid: ++g.invalid; break;
      case engine::Outcome::no_grasp: ++g.no_grasp; break;
    }
    if (row.outcome == engine::Outcome::invalid || row.outcome == engine::Outcome::no_grasp) return;
    for (std::size_t i = 0; i < kMetricNames.size(); ++i) g.metrics[i].add(metric_value(row.metrics, i));
    g.measures.resize(row.metrics.measures.size());
    for (std::size_t i = 0; i < g.measures.size(); ++i) {
      if (!std::isnan(row.metrics.measures[i])) g.measures[i].add(row.metrics.measures[i]);
    }
  });
  for (auto& [index, group] : groups) summary.groups.push_back(std::move(group));
  summary.comparisons = compare_policies(summary.groups);
  return summary;
}

void write_summary_json(const SweepSummary& summary, const RunContext& context,
                        const std::filesystem::path& file) {
  Json root = Json::object();
  root["experiment"] = summary.meta.experiment;
  root["context"] = context_json(context, summary);
  Json groups = Json::array();
  for (const GroupSummary& g : summary.groups) {
    Json group = Json::object();
    group["key"] = key_json(g, summary.meta, /*with_policy=*/true);
    group["trials"] = g.trials;
    group["outcomes"] = {{"held", g.held}, {"slipped", g.slipped}, {"damaged", g.damaged},
                         {"invalid", g.invalid}, {"no_grasp", g.no_grasp}};
    group["success_rate"] = g.success_rate();
    group["success_ci95"] = interval_json(g.success_ci95());
    Json metrics = Json::object();
    for (std::size_t i = 0; i < kMetricNames.size(); ++i) {
      const RunningStats& stats = g.metrics[i];
      metrics[std::string(kMetricNames[i])] = {
          {"mean", stats.mean()}, {"std", stats.std()}, {"min", stats.min()}, {"max", stats.max()}};
    }
    for (std::size_t i = 0; i < g.measures.size() && i < summary.meta.measure_keys.size(); ++i) {
      const RunningStats& stats = g.measures[i];
      metrics[summary.meta.measure_keys[i]] = {
          {"mean", stats.mean()}, {"std", stats.std()}, {"min", stats.min()}, {"max", stats.max()}};
    }
    group["metrics"] = std::move(metrics);
    groups.push_back(std::move(group));
  }
  root["groups"] = std::move(groups);
  Json comparisons = Json::array();
  for (const PolicyComparison& c : summary.comparisons) {
    const GroupSummary& a = summary.groups[c.group_a];
    const GroupSummary& b = summary.groups[c.group_b];
    Json comparison = Json::object();
    comparison["key"] = key_json(a, summary.meta, /*with_policy=*/false);
    comparison["policy_a"] = a.policy;
    comparison["policy_b"] = b.policy;
    comparison["success_rate_a"] = a.success_rate();
    comparison["success_rate_b"] = b.success_rate();
    comparison["difference"] = c.difference.difference;
    comparison["difference_ci95"] = interval_json(c.difference.ci);
    comparisons.push_back(std::move(comparison));
  }
  root["comparisons"] = std::move(comparisons);
  write_file_atomically(file, root.dump(2) + "\n");
}

void write_summary_markdown(const SweepSummary& summary, const RunContext& context,
                            const std::filesystem::path& file) {
  const StoreMeta& meta = summary.meta;
  std::string out = "# " + meta.experiment + " — summary\n\n" + context_markdown(context) + "\n";
  out += "Finished " + std::to_string(summary.trials_finished) + " of " +
         std::to_string(meta.trial_count) + " trials. Success = held / trials (invalid trials "
         "count as failures), with its 95 % Wilson score interval; metrics exclude invalid "
         "trials.\n";
  // The "no grasp" column only where a grasp stage could find none.
  const bool any_no_grasp = std::any_of(summary.groups.begin(), summary.groups.end(),
                                        [](const GroupSummary& g) { return g.no_grasp > 0; });
  if (any_no_grasp) {
    out += "A no-grasp trial (its grasp stage found no pre-grasp: trials.csv's invalid_reason says why) "
           "counts as a failure and has no metrics.\n";
  }
  if (summary.trials_without_group > 0) {
    out += "\n**" + std::to_string(summary.trials_without_group) +
           " trials threw an exception before producing a result** and belong to no group; "
           "trials.csv has their messages (invalid_reason).\n";
  }
  // Objects in order of first appearance.
  std::vector<std::string> objects;
  for (const GroupSummary& g : summary.groups) {
    if (std::find(objects.begin(), objects.end(), g.object) == objects.end()) objects.push_back(g.object);
  }
  for (const std::string& object : objects) {
    out += "\n## Object `" + object + "`\n\n";
    std::vector<std::string> columns = {"policy"};
    for (const std::string& key : meta.swept_keys) columns.push_back(cell(key));
    for (const char* c : {"trials", "held", "slipped", "damaged", "invalid"}) columns.emplace_back(c);
    if (any_no_grasp) columns.emplace_back("no grasp");
    for (const char* c : {"success [95 % CI]", "mean peak grip (N)"}) columns.emplace_back(c);
    for (const std::string& key : meta.measure_keys) columns.push_back("max " + cell(key));
    append_table_header(out, columns);
    for (const GroupSummary& g : summary.groups) {
      if (g.object != object) continue;
      std::vector<std::string> cells = {cell(g.policy)};
      for (const ParameterValue& p : g.swept) cells.push_back(cell(parameter_text(p)));
      for (const std::uint64_t n : {g.trials, g.held, g.slipped, g.damaged, g.invalid}) {
        cells.push_back(std::to_string(n));
      }
      if (any_no_grasp) cells.push_back(std::to_string(g.no_grasp));
      cells.push_back(rate_with_ci(g.success_rate(), g.success_ci95()));
      const double peak = g.metrics[0].mean();
      cells.push_back(std::isnan(peak) ? "–" : format("%.3f", peak));
      for (std::size_t i = 0; i < meta.measure_keys.size(); ++i) {
        const double worst = i < g.measures.size() && g.measures[i].count() > 0 ? g.measures[i].max() : NAN;
        cells.push_back(std::isnan(worst) ? "–" : format("%.3g", worst));
      }
      append_table_row(out, cells);
    }
  }
  if (!summary.comparisons.empty()) {
    out += "\n## Policy comparisons\n\nDifference in success rate, A − B, with its 95 % interval "
           "(Newcombe's hybrid score method).\n\n";
    std::vector<std::string> columns = {"object"};
    for (const std::string& key : meta.swept_keys) columns.push_back(cell(key));
    for (const char* c : {"policy A", "policy B", "success A", "success B", "A − B [95 % CI]"}) {
      columns.emplace_back(c);
    }
    append_table_header(out, columns);
    for (const PolicyComparison& c : summary.comparisons) {
      const GroupSummary& a = summary.groups[c.group_a];
      const GroupSummary& b = summary.groups[c.group_b];
      std::vector<std::string> cells = {cell(a.object)};
      for (const ParameterValue& p : a.swept) cells.push_back(cell(parameter_text(p)));
      cells.push_back(cell(a.policy));
      cells.push_back(cell(b.policy));
      cells.push_back(percent(a.success_rate()));
      cells.push_back(percent(b.success_rate()));
      const ProportionDifference& d = c.difference;
      cells.push_back(std::isnan(d.difference)
                          ? "–"
                          : format("%+.1f pp [%+.1f, %+.1f]", 100.0 * d.difference,
                                   100.0 * d.ci.lo, 100.0 * d.ci.hi));
      append_table_row(out, cells);
    }
  }
  write_file_atomically(file, out);
}

}  // namespace griplab::experiments
