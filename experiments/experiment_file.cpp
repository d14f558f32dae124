#include "experiments/experiment_file.h"

#include "engine/input_error.h"
#include "experiments/number_format.h"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace griplab::experiments {
namespace {

std::string where(const std::filesystem::path& file, const toml::node& node) {
  std::ostringstream os;
  os << file.string() << ":" << node.source().begin.line;
  return os.str();
}

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what) {
  throw InputError(origin + ": " + key + ": " + what);
}

ConfigValue leaf_value(const std::filesystem::path& file, const std::string& key,
                       const toml::node& node) {
  ConfigValue v;
  v.origin = where(file, node);
  if (const auto* d = node.as_floating_point()) {
    v.value = d->get();
  } else if (const auto* i = node.as_integer()) {
    v.value = static_cast<double>(i->get());
  } else if (const auto* b = node.as_boolean()) {
    v.value = b->get();
  } else if (const auto* s = node.as_string()) {
    v.value = s->get();
  } else if (const auto* a = node.as_array()) {
    std::vector<double> list;
    for (const toml::node& item : *a) {
      const auto x = item.value<double>();
      if (!x) fail(v.origin, key, "expected a list of numbers");
      list.push_back(*x);
    }
    v.value = list;
  } else {
    fail(v.origin, key, "expected a number, boolean, text or list of numbers");
  }
  return v;
}

/// The `value` of an axis value written as an inline table (SweepAxis::linked).
const toml::node* linked_value(const std::filesystem::path& file, const std::string& key, const toml::table& t) {
  const toml::node* v = t.get("value");
  if (!v) fail(where(file, t), key, "a linked axis value is a table { value = v, \"other.key\" = x, ... }");
  return v;
}

/// Flattens `table` into `out` with `prefix`; mesh paths become absolute.
void flatten(const std::filesystem::path& file, const toml::table& table, const std::string& prefix,
             FlatConfig& out) {
  for (const auto& [k, node] : table) {
    const std::string key = prefix + std::string(k.str());
    if (const auto* sub = node.as_table()) {
      flatten(file, *sub, key + ".", out);
      continue;
    }
    ConfigValue v = leaf_value(file, key, node);
    if (key.ends_with(".mesh") && v.is_text()) {
      std::filesystem::path p = std::get<std::string>(v.value);
      if (p.is_relative()) p = file.parent_path() / p;
      v.value = p.lexically_normal().string();
    }
    out[key] = std::move(v);
  }
}

toml::table parse_toml(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string() + (std::filesystem::exists(path, ec) ? ": not a regular file"
                                                                        : ": no such file"));
  }
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open the file");
  try {
    return toml::parse(in, path.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path.string() << ":" << e.source().begin.line << ": malformed TOML: " << e.description();
    throw InputError(os.str());
  }
}

std::vector<ConfigValue> axis_values(const std::filesystem::path& file, const std::string& key,
                                     const toml::node& node) {
  std::vector<ConfigValue> values;
  const std::string origin = where(file, node);
  if (const auto* a = node.as_array()) {
    for (const toml::node& item : *a) {
      const toml::table* linked = item.as_table();
      values.push_back(leaf_value(file, key, linked ? *linked_value(file, key, *linked) : item));
    }
  } else if (const auto* t = node.as_table()) {
    const auto start = (*t)["start"].value<double>();
    const auto stop = (*t)["stop"].value<double>();
    const auto step = (*t)["step"].value<double>();
    if (!start || !stop || !step) fail(origin, key, "a range needs numbers start, stop and step");
    if (!(*step > 0.0) || *stop < *start) {
      fail(origin, key, "a range needs step > 0 and stop >= start");
    }
    // Values start + i step, rounded to 12 significant digits so 0.1 + 0.2 reads as 0.3.
    const double count = std::floor((*stop - *start) / *step + 1e-9) + 1.0;
    if (!std::isfinite(count) || count > static_cast<double>(kMaxAxisValues)) {
      fail(origin, key, "a range of " + (std::isfinite(count) ? std::to_string(count) : "infinitely many") +
                            " values: at most " + std::to_string(kMaxAxisValues) + " per axis");
    }
    const auto n = static_cast<long>(count) - 1;
    for (long i = 0; i <= n; ++i) {
      ConfigValue v;
      v.origin = origin;
      const double x = *start + static_cast<double>(i) * *step;
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.12g", x);
      v.value = std::strtod(buf, nullptr);
      values.push_back(v);
    }
  } else {
    fail(origin, key, "a sweep axis is a list [a, b, ...] or a range {start, stop, step}");
  }
  if (values.empty()) fail(origin, key, "a sweep axis needs at least one value");
  return values;
}

bool is_distribution(const toml::table& t) {
  for (const char* k : {"relative", "uniform", "normal", "log_uniform", "choice"}) {
    if (t.contains(k)) return true;
  }
  return false;
}

RandomDraw parse_draw(const std::filesystem::path& file, const std::string& key,
                      const toml::table& t) {
  RandomDraw d;
  d.key = key;
  d.origin = where(file, t);
  const auto pair = [&](const char* name, double& lo, double& hi) {
    const toml::array* a = t[name].as_array();
    if (!a || a->size() != 2 || !(*a)[0].value<double>() || !(*a)[1].value<double>()) {
      fail(d.origin, key, std::string(name) + " needs two numbers [a, b]");
    }
    lo = *(*a)[0].value<double>();
    hi = *(*a)[1].value<double>();
  };
  int kinds = 0;
  for (const char* kind : {"relative", "uniform", "log_uniform", "normal", "choice"}) {
    kinds += t.contains(kind) ? 1 : 0;
  }
  if (kinds != 1) {
    fail(d.origin, key, "a draw has exactly one of relative, uniform, log_uniform, normal or "
                        "choice (found " + std::to_string(kinds) + ")");
  }
  for (const auto& [field, unused] : t) {
    const std::string f(field.str());
    const bool bound = f == "min" || f == "max";
    if (bound && !t.contains("normal") && !t.contains("relative")) {
      fail(d.origin, key, f + " applies to a normal or relative draw only");
    }
    if (!bound && f != "relative" && f != "uniform" && f != "log_uniform" && f != "normal" &&
        f != "choice") {
      fail(d.origin, key, "unknown field '" + f + "' in a draw");
    }
  }
  if (t.contains("relative")) {
    d.kind = DistributionKind::relative;
    const auto r = t["relative"].value<double>();
    if (!r || !(*r >= 0.0 && *r < 1.0)) fail(d.origin, key, "relative needs a number in [0, 1)");
    d.a = *r;
    d.min = t["min"].value<double>().value_or(d.min);
    d.max = t["max"].value<double>().value_or(d.max);
    if (!(d.max >= d.min)) fail(d.origin, key, "relative needs min <= max");
  } else if (t.contains("uniform")) {
    d.kind = DistributionKind::uniform;
    pair("uniform", d.a, d.b);
    if (!(d.b >= d.a)) fail(d.origin, key, "uniform needs lo <= hi");
  } else if (t.contains("log_uniform")) {
    d.kind = DistributionKind::log_uniform;
    pair("log_uniform", d.a, d.b);
    if (!(d.a > 0.0 && d.b >= d.a)) fail(d.origin, key, "log_uniform needs 0 < lo <= hi");
  } else if (t.contains("normal")) {
    d.kind = DistributionKind::normal;
    pair("normal", d.a, d.b);
    if (!(d.b >= 0.0)) fail(d.origin, key, "normal needs std >= 0");
    d.min = t["min"].value<double>().value_or(d.min);
    d.max = t["max"].value<double>().value_or(d.max);
    if (!(d.max >= d.min)) fail(d.origin, key, "normal needs min <= max");
  } else {
    d.kind = DistributionKind::choice;
    const toml::array* a = t["choice"].as_array();
    if (!a || a->empty()) fail(d.origin, key, "choice needs a non-empty list");
    for (const toml::node& item : *a) d.choices.push_back(leaf_value(file, key, item));
  }
  return d;
}

void collect_random(const std::filesystem::path& file, const toml::table& table,
                    const std::string& prefix, std::vector<RandomDraw>& out) {
  for (const auto& [k, node] : table) {
    const std::string key = prefix + std::string(k.str());
    const toml::table* t = node.as_table();
    if (!t) fail(where(file, node), key, "a random draw is a table such as { relative = 0.05 }");
    if (is_distribution(*t)) {
      out.push_back(parse_draw(file, key, *t));
    } else {
      collect_random(file, *t, key + ".", out);
    }
  }
}

/// The settings linked to each value of an axis (SweepAxis::linked).
std::vector<FlatConfig> axis_links(const std::filesystem::path& file, const std::string& key, const toml::node& node) {
  std::vector<FlatConfig> links;
  const toml::array* a = node.as_array();
  if (!a) return links;
  for (const toml::node& item : *a) {
    FlatConfig linked;
    if (const toml::table* t = item.as_table()) {
      for (const auto& [lk, ln] : *t) {
        const std::string other(lk.str());
        if (other == "value") continue;
        if (other == key) fail(where(file, ln), key, "a linked setting cannot be the axis itself");
        if (ln.is_table()) fail(where(file, ln), key + ": " + other, "expected a value, not a table");
        linked[other] = leaf_value(file, other, ln);
      }
    }
    links.push_back(std::move(linked));
  }
  return links;
}

void collect_sweep(const std::filesystem::path& file, const toml::table& table,
                   const std::string& prefix, std::vector<SweepAxis>& out) {
  for (const auto& [k, node] : table) {
    const std::string key = prefix + std::string(k.str());
    const toml::table* t = node.as_table();
    if (t && !t->contains("start")) {
      collect_sweep(file, *t, key + ".", out);
    } else {
      SweepAxis axis{key, axis_values(file, key, node), axis_links(file, key, node)};
      axis.linked.resize(axis.values.size());
      out.push_back(std::move(axis));
    }
  }
}

/// "fragile: egg, tomato; fruit: ycb_plum" -> [(fragile, [egg, tomato]), (fruit, [ycb_plum])].
std::vector<ObjectFamily> parse_families(const std::string& origin, const std::string& text) {
  std::vector<ObjectFamily> families;
  const auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
    return s;
  };
  std::stringstream blocks(text);
  for (std::string block; std::getline(blocks, block, ';');) {
    if (trim(block).empty()) continue;
    const auto colon = block.find(':');
    if (colon == std::string::npos || trim(block.substr(0, colon)).empty()) {
      fail(origin, "report.families", "\"" + trim(block) + "\": expected \"family: object, object\"");
    }
    ObjectFamily f{trim(block.substr(0, colon)), {}};
    std::stringstream names(block.substr(colon + 1));
    for (std::string name; std::getline(names, name, ',');) {
      if (!trim(name).empty()) f.objects.push_back(trim(name));
    }
    if (f.objects.size() > kMaxAxisValues) fail(origin, "report.families", "too many objects");
    families.push_back(std::move(f));
  }
  return families;
}

constexpr const char* kTraceTrialsKey = "report.trace_trials";
constexpr const char* kSnapshotTrialsKey = "report.snapshot_trials";

/// One of the [report] lists of trial indices, while a file and its overrides are read.
struct TrialList {
  const char* key;
  const char* unused;  ///< what a dropped list is not: "traced", "drawn"
  std::vector<std::uint64_t>& trials;
  std::string& dropped;
  std::string origin;
  bool set = false;  ///< by --set
};

/// Appends trial index `value` (written as `text`) to `list`; refuses a negative or
/// fractional index and one listed twice. The range is checked once the sweep is known.
void add_trial_index(TrialList& list, double value, const std::string& text, const std::string& origin) {
  if (!(value >= 0.0 && value == std::floor(value) && value < 9e15)) {
    fail(origin, list.key, text + ": expected a trial index (an integer >= 0)");
  }
  const auto trial = static_cast<std::uint64_t>(value);
  if (std::find(list.trials.begin(), list.trials.end(), trial) != list.trials.end()) {
    fail(origin, list.key, text + ": listed twice");
  }
  list.trials.push_back(trial);
}

/// `list` = [i, j, ...] from the file: a list of integers.
void read_trial_list(const std::filesystem::path& file, const toml::node& node, TrialList& list) {
  const toml::array* items = node.as_array();
  if (!items) fail(where(file, node), list.key, "expected a list of trial indices, e.g. [0, 12]");
  list.trials.clear();
  list.origin = where(file, node);
  for (const toml::node& item : *items) {
    std::ostringstream text;
    item.visit([&](const auto& n) { text << n; });
    const toml::value<std::int64_t>* index = item.as_integer();
    add_trial_index(list, index ? static_cast<double>(index->get()) : -1.0, text.str(), where(file, item));
  }
}

/// `list` = the value of a --set.
void set_trial_list(const ConfigValue& v, TrialList& list) {
  std::vector<double> values;
  if (const auto* numbers = std::get_if<std::vector<double>>(&v.value)) {
    values = *numbers;
  } else if (v.is_number()) {
    values = {std::get<double>(v.value)};
  } else {
    fail("--set", list.key, v.to_text() + ": expected a list of trial indices, e.g. [0, 12]");
  }
  list.trials.clear();
  for (const double x : values) add_trial_index(list, x, format_number(x), "--set");
  list.origin = "--set";
  list.set = true;
}

/// Every listed trial must be a trial of `e` (0 <= index < trial_count()).
void check_trials_in_range(const ExperimentFile& e, const TrialList& list) {
  for (const std::uint64_t t : list.trials) {
    if (t < e.trial_count()) continue;
    fail(list.origin, list.key,
         std::to_string(t) + ": no such trial; the experiment has " +
             std::to_string(e.trial_count()) + " trials (" + std::to_string(e.group_count()) +
             " groups x " + std::to_string(e.trials_per_group) + "), numbered 0 to " +
             std::to_string(e.trial_count() - 1));
  }
}

/// Trial t is trial t % trials_per_group of group t / trials_per_group: once the grid or the
/// trials per group change, the file's indices would name other trials, so they are dropped
/// (with a line for the user) unless --set gave the list anew.
void drop_renumbered(const ExperimentFile& e, std::uint64_t file_groups, std::uint64_t file_trials_per_group,
                     TrialList& list) {
  if (list.set || list.trials.empty()) return;
  if (e.group_count() == file_groups && e.trials_per_group == file_trials_per_group) return;
  list.dropped = list.origin + ": " + list.key + " = [" + index_list_text(list.trials) + "]" +
                 " not " + list.unused + ": --trials or --set changed the numbering of the trials (" +
                 std::to_string(e.group_count()) + " groups x " + std::to_string(e.trials_per_group) +
                 ", the file has " + std::to_string(file_groups) + " x " + std::to_string(file_trials_per_group) +
                 "); choose others with --set " + list.key + "=[...]";
  list.trials.clear();
}

}  // namespace

namespace {

/// The [experiment] key's integer field, or null for other keys.
std::uint64_t* experiment_integer(ExperimentFile& e, const std::string& key) {
  if (key == "experiment.trials_per_group") return &e.trials_per_group;
  if (key == "experiment.seed") return &e.seed;
  if (key == "experiment.max_groups") return &e.max_groups;
  if (key == "experiment.max_trials") return &e.max_trials;
  return nullptr;
}

/// Refuses a grid or trial count above the file's bounds, or one that does not fit in 64
/// bits, before anything is sized by it.
void check_sizes(const ExperimentFile& e) {
  std::uint64_t groups = 1;
  std::string axes;
  for (const SweepAxis& a : e.sweep) {
    axes += (axes.empty() ? "" : " x ") + std::to_string(a.values.size());
    if (groups > e.max_groups / a.values.size()) {
      throw InputError(e.path.string() + ": [sweep] grid of " + axes +
                       " values is more than experiment.max_groups = " +
                       std::to_string(e.max_groups) + " groups (raise it to run such a grid)");
    }
    groups *= a.values.size();
  }
  if (e.trials_per_group > e.max_trials / groups) {
    throw InputError(e.path.string() + ": " + std::to_string(groups) + " groups x " +
                     std::to_string(e.trials_per_group) +
                     " trials per group is more than experiment.max_trials = " +
                     std::to_string(e.max_trials) + " (raise it to run more trials)");
  }
}

}  // namespace

std::uint64_t ExperimentFile::group_count() const {
  std::uint64_t n = 1;
  for (const SweepAxis& a : sweep) n *= a.values.size();  // bounded by check_sizes()
  return n;
}

std::vector<KeyInfo> experiment_file_keys() {
  const ExperimentFile d;
  const auto whole = [](std::uint64_t n) { return std::to_string(n); };
  return {
      {"experiment.name", "the file's name", "", "text", "name in reports and the run folder"},
      {"experiment.description", "\"\"", "", "text", "one line for the reports"},
      {"experiment.trials_per_group", whole(d.trials_per_group), "1", "whole number >= 1",
       "trials at every grid point (--trials overrides)"},
      {"experiment.seed", whole(d.seed), "1", "whole number in [0, 2^63) (--seed: [0, 2^64))",
       "master seed; every trial's seed derives from it and the trial index (--seed overrides)"},
      {"experiment.max_groups", whole(d.max_groups), "1", "whole number >= 1",
       "largest grid the file may define; a bigger one is refused"},
      {"experiment.max_trials", whole(d.max_trials), "1", "whole number >= 1",
       "largest trial count the file may define; a bigger one is refused"},
      {"experiment.paired_axes", "[]", "", "[sweep] keys",
       "axes whose values share their trials' seeds (paired comparisons: the same draws for each value)"},
      {"report.table", "\"none\"", "", "bands | league | none", "paper table (or league.md) laid out by report.key"},
      {"report.families", "\"\"", "", "\"family: object, object; family: ...\"",
       "league.md's column blocks: object cards by family (the others: \"other\")"},
      {"report.key", "\"\"", "", "a [sweep] key", "the swept key the paper table is laid out by"},
      {"report.trace_trials", "[]", "", "trial indices < trial count",
       "trials traced after an unsharded run (trace CSV and figure)"},
      {"report.snapshot_trials", "[]", "", "trial indices < trial count",
       "articulated hands: trials drawn after an unsharded run (PNG pictures of its stages)"},
  };
}

std::filesystem::path griplab_home() {
  if (const char* env = std::getenv("GRIPLAB_HOME"); env && *env) return env;
  return GRIPLAB_SOURCE_DIR;
}

std::filesystem::path find_experiment(const std::string& name_or_path) {
  const std::filesystem::path direct(name_or_path);
  if (std::filesystem::is_regular_file(direct)) return direct;
  const std::filesystem::path named = griplab_home() / "experiments" / (name_or_path + ".toml");
  if (std::filesystem::is_regular_file(named)) return named;
  throw InputError("experiment '" + name_or_path + "': no such file, and no " + named.string() +
                   " (see `griplab list experiments`)");
}

FlatConfig load_flat_toml(const std::filesystem::path& path, const std::string& key_prefix) {
  const toml::table table = parse_toml(path);
  FlatConfig out;
  flatten(path, table, key_prefix, out);
  return out;
}

ExperimentFile load_experiment(const std::filesystem::path& path,
                               const std::vector<std::string>& overrides) {
  const toml::table table = parse_toml(path);
  if (table.empty()) {
    throw InputError(path.string() + ": no tables: an experiment file needs at least an [object] "
                     "(README, \"Experiment files\")");
  }
  ExperimentFile e;
  e.path = path;
  e.name = path.stem().string();
  std::array<TrialList, 2> lists = {
      TrialList{kTraceTrialsKey, "traced", e.trace_trials, e.trace_trials_dropped, "", false},
      TrialList{kSnapshotTrialsKey, "drawn", e.snapshot_trials, e.snapshot_trials_dropped, "", false}};
  const auto list_named = [&](const std::string& key) -> TrialList* {
    for (TrialList& l : lists) {
      if (key == l.key) return &l;
    }
    return nullptr;
  };
  {
    std::ifstream in(path);
    std::ostringstream os;
    os << in.rdbuf();
    e.text = os.str();
  }
  for (const auto& [k, node] : table) {
    const std::string section(k.str());
    if (section == "experiment") {
      const toml::table* t = node.as_table();
      if (!t) fail(where(path, node), "experiment", "expected a table");
      for (const auto& [ek, en] : *t) {
        const std::string key = "experiment." + std::string(ek.str());
        if (key == "experiment.name") {
          e.name = en.value<std::string>().value_or(e.name);
        } else if (key == "experiment.description") {
          e.description = en.value<std::string>().value_or("");
        } else if (key == "experiment.paired_axes") {
          const toml::array* list = en.as_array();
          if (!list) fail(where(path, en), key, "expected a list of [sweep] keys");
          for (const toml::node& item : *list) {
            const auto name = item.value<std::string>();
            if (!name) fail(where(path, item), key, "expected a list of [sweep] keys");
            e.paired_axes.push_back(*name);
          }
        } else if (std::uint64_t* field = experiment_integer(e, key)) {
          const auto v = en.value<std::int64_t>();
          const std::int64_t min = key == "experiment.seed" ? 0 : 1;
          if (!v || *v < min) {
            fail(where(path, en), key, "expected a whole number >= " + std::to_string(min));
          }
          *field = static_cast<std::uint64_t>(*v);
        } else {
          fail(where(path, en), key,
               "unknown key (valid: name, description, trials_per_group, seed, max_groups, "
               "max_trials, paired_axes)");
        }
      }
    } else if (section == "report") {
      const toml::table* t = node.as_table();
      if (!t) fail(where(path, node), "report", "expected a table");
      for (const auto& [rk, rn] : *t) {
        const std::string key = "report." + std::string(rk.str());
        if (TrialList* list = list_named(key)) {
          read_trial_list(path, rn, *list);
          continue;
        }
        const auto text = rn.value<std::string>();
        if (!text) fail(where(path, rn), key, "expected text");
        if (key == "report.table") {
          if (*text == "bands") {
            e.report_table = PaperTable::bands;
          } else if (*text == "league") {
            e.report_table = PaperTable::league;
          } else if (*text != "none") {
            fail(where(path, rn), key, "\"" + *text + "\": expected \"bands\", \"league\" or \"none\"");
          }
        } else if (key == "report.key") {
          e.report_key = *text;
        } else if (key == "report.families") {
          e.report_families = parse_families(where(path, rn), *text);
        } else {
          fail(where(path, rn), key, "unknown key (valid: table, key, families, trace_trials, snapshot_trials)");
        }
      }
    } else if (section == "sweep") {
      if (const toml::table* t = node.as_table()) collect_sweep(path, *t, "", e.sweep);
    } else if (section == "random") {
      if (const toml::table* t = node.as_table()) collect_random(path, *t, "", e.random);
    } else if (const toml::table* t = node.as_table()) {
      flatten(path, *t, section + ".", e.fixed);
    } else {
      fail(where(path, node), section, "top-level values must be inside a [section]");
    }
  }

  const auto swept = [&](const std::string& key) {
    return std::any_of(e.sweep.begin(), e.sweep.end(), [&](const SweepAxis& a) { return a.key == key; });
  };
  if (e.report_table != PaperTable::none && !swept(e.report_key)) {
    throw InputError(path.string() + ": report.key = \"" + e.report_key +
                     "\": expected one of the [sweep] keys");
  }
  for (const std::string& key : e.paired_axes) {
    if (!swept(key)) throw InputError(path.string() + ": experiment.paired_axes: \"" + key + "\" is not a [sweep] key");
  }

  check_sizes(e);
  for (const TrialList& list : lists) check_trials_in_range(e, list);
  const std::uint64_t file_groups = e.group_count();
  const std::uint64_t file_trials_per_group = e.trials_per_group;

  // --set KEY=VALUE: the one value replaces a fixed, swept or random key.
  if (!overrides.empty()) e.text += "\n# --set overrides\n";
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--set " + o + ": expected KEY=VALUE, e.g. --set policy.K_L=1.3");
    }
    const std::string key = o.substr(0, eq);
    ConfigValue v = parse_cli_value(o.substr(eq + 1), "--set " + key);
    if (std::uint64_t* field = experiment_integer(e, key)) {
      // Read from the text, exactly: through a double 2^53 + 1 would become 2^53.
      const auto n = parse_uint64(o.substr(eq + 1));
      const bool is_seed = key == "experiment.seed";
      if (!n || (!is_seed && *n == 0)) {
        throw InputError("--set " + o + ": expected a whole number from " +
                         (is_seed ? "0" : "1") + " to 18446744073709551615");
      }
      *field = *n;
    } else if (TrialList* list = list_named(key)) {
      set_trial_list(v, *list);
    } else {
      if (key.ends_with(".mesh") && v.is_text()) {
        if (std::get<std::string>(v.value).empty()) fail("--set", key, "\"\": expected a mesh file");
        v.value = std::filesystem::absolute(std::get<std::string>(v.value)).lexically_normal().string();
      }
      // A list on a swept key gives the axis new values; anything else fixes the key.
      const auto axis = std::find_if(e.sweep.begin(), e.sweep.end(),
                                     [&](const SweepAxis& a) { return a.key == key; });
      if (axis != e.sweep.end() && std::holds_alternative<std::vector<double>>(v.value)) {
        axis->values.clear();
        for (double x : std::get<std::vector<double>>(v.value)) axis->values.push_back({x, v.origin});
        if (axis->values.empty()) throw InputError("--set " + o + ": a sweep axis needs values");
        axis->linked.assign(axis->values.size(), FlatConfig{});
        e.text += key + " = " + v.to_text() + "\n";
        continue;
      }
      std::erase_if(e.sweep, [&](const SweepAxis& a) { return a.key == key; });
      std::erase_if(e.random, [&](const RandomDraw& d) { return d.key == key; });
      e.fixed[key] = v;
    }
    e.text += key + " = " + v.to_text() + "\n";
  }
  check_sizes(e);
  for (TrialList& list : lists) {
    drop_renumbered(e, file_groups, file_trials_per_group, list);
    check_trials_in_range(e, list);
  }
  // A --set that fixed the report's axis leaves nothing to lay the paper table out by.
  if (e.report_table != PaperTable::none && !swept(e.report_key)) e.report_table = PaperTable::none;
  return e;
}

}  // namespace griplab::experiments
