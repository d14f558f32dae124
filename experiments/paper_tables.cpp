#include "experiments/paper_tables.h"

#include "engine/input_error.h"
#include "experiments/number_format.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace griplab::experiments {
namespace {

struct Counts {
  std::uint64_t trials = 0, slip = 0, safe = 0, damage = 0, invalid = 0;
};

std::string band_result(const std::map<std::string, Counts>& by_object) {
  bool all_slip = true;
  bool all_safe = true;
  std::vector<std::string> damaged;
  for (const auto& [object, c] : by_object) {
    all_slip = all_slip && c.slip == c.trials;
    all_safe = all_safe && c.safe == c.trials;
    if (2 * c.damage > c.trials) damaged.push_back(object);
  }
  if (all_slip) return "all slip";
  if (all_safe) return "all safe";
  if (!damaged.empty()) {
    std::string out;
    for (std::size_t i = 0; i < damaged.size(); ++i) out += (i ? ", " : "") + damaged[i];
    return out + " damage";
  }
  return "mixed";
}

std::string bands(const SweepSummary& summary, const std::string& key) {
  const auto& keys = summary.meta.swept_keys;
  const auto it = std::find(keys.begin(), keys.end(), key);
  if (it == keys.end()) throw InputError("report.key = \"" + key + "\": not a swept key");
  const auto index = static_cast<std::size_t>(it - keys.begin());

  std::map<double, std::map<std::string, Counts>> table;  // value -> object -> counts
  std::vector<std::string> objects;
  for (const GroupSummary& g : summary.groups) {
    const ParameterValue& v = g.swept[index];
    if (v.is_text) throw InputError("report.key = \"" + key + "\": not a numeric swept key");
    Counts& c = table[v.number][g.object];
    c.trials += g.trials;
    c.slip += g.slipped;
    c.safe += g.held;
    c.damage += g.damaged;
    c.invalid += g.invalid;
    if (std::find(objects.begin(), objects.end(), g.object) == objects.end()) {
      objects.push_back(g.object);
    }
  }

  std::ostringstream os;
  os << "\n## Counts per " << key << " (slip / safe / damage of the trials)\n\n| " << key;
  for (const auto& o : objects) os << " | " << o;
  os << " |\n|---";
  for (std::size_t i = 0; i < objects.size(); ++i) os << "|---";
  os << "|\n";
  for (const auto& [value, by_object] : table) {
    os << "| " << format_number(value);
    for (const auto& o : objects) {
      const auto c = by_object.find(o);
      if (c == by_object.end()) {
        os << " | -";
      } else {
        os << " | " << c->second.slip << " / " << c->second.safe << " / " << c->second.damage;
        if (c->second.invalid) os << " (" << c->second.invalid << " invalid)";
      }
    }
    os << " |\n";
  }

  os << "\n## Result bands (the paper's Table I layout)\n\n| " << key << " | Result |\n|---|---|\n";
  std::string current;
  double lo = 0.0;
  double hi = 0.0;
  const auto flush = [&] {
    if (current.empty()) return;
    os << "| " << format_number(lo);
    if (hi != lo) os << "-" << format_number(hi);
    os << " | " << current << " |\n";
  };
  for (const auto& [value, by_object] : table) {
    const std::string result = band_result(by_object);
    if (result != current) {
      flush();
      current = result;
      lo = value;
    }
    hi = value;
  }
  flush();
  return os.str();
}

}  // namespace

std::string paper_table_markdown(const SweepSummary& summary, PaperTable table,
                                 const std::string& key) {
  switch (table) {
    case PaperTable::none: return {};
    case PaperTable::bands: return bands(summary, key);
    case PaperTable::league: return {};
  }
  return {};
}

}  // namespace griplab::experiments
