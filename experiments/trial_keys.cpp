#include "experiments/trial_keys.h"

#include "engine/input_error.h"
#include "experiments/number_format.h"

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <utility>

namespace griplab::experiments {
namespace {

/// Collects every key of visit_trial_fields with its default value as text and its doc.
struct KeyLister {
  std::vector<KeyInfo> keys;
  void operator()(const std::string& k, double& x, const KeyDoc& d) { add(k, format_number(x), d); }
  void operator()(const std::string& k, int& x, const KeyDoc& d) { add(k, std::to_string(x), d); }
  void operator()(const std::string& k, bool& x, const KeyDoc& d) { add(k, x ? "true" : "false", d); }
  void operator()(const std::string& k, std::string& x, const KeyDoc& d) { add(k, "\"" + x + "\"", d); }
  void operator()(const std::string& k, std::filesystem::path& x, const KeyDoc& d) {
    add(k, "\"" + x.string() + "\"", d);
  }
  void operator()(const std::string& k, std::vector<double>& x, const KeyDoc& d) {
    add(k, ConfigValue{x, ""}.to_text(), d);
  }
  void operator()(const std::string& k, Eigen::Vector3d& x, const KeyDoc& d) {
    add(k, "[" + format_number(x[0]) + ", " + format_number(x[1]) + ", " + format_number(x[2]) + "]", d);
  }
  template <class E>
  void choice(const std::string& k, E& x, const KeyDoc& d,
              std::initializer_list<std::pair<const char*, E>> opts) {
    std::string text;
    std::string names;
    for (const auto& [name, value] : opts) {
      if (value == x) text = std::string("\"") + name + "\"";
      names += (names.empty() ? "" : " | ") + std::string(name);
    }
    keys.push_back({k, text, d.unit, names, d.meaning});
  }

 private:
  void add(const std::string& k, std::string text, const KeyDoc& d) {
    keys.push_back({k, std::move(text), d.unit, d.range, d.meaning});
  }
};

/// Reads typed values from a flat config, remembering which keys it consumed.
class ConfigReader {
 public:
  explicit ConfigReader(const FlatConfig& cfg) : cfg_(cfg) {}

  void operator()(const std::string& k, double& x, const KeyDoc&) {
    if (const ConfigValue* v = find(k)) x = number(k, *v);
  }
  void operator()(const std::string& k, int& x, const KeyDoc&) {
    if (const ConfigValue* v = find(k)) {
      const double d = number(k, *v);
      if (d != std::floor(d) || std::abs(d) > 1e9) bad(k, *v, "an integer");
      x = static_cast<int>(d);
    }
  }
  void operator()(const std::string& k, bool& x, const KeyDoc&) {
    if (const ConfigValue* v = find(k)) {
      if (!std::holds_alternative<bool>(v->value)) bad(k, *v, "true or false");
      x = std::get<bool>(v->value);
    }
  }
  void operator()(const std::string& k, std::string& x, const KeyDoc&) {
    if (const ConfigValue* v = find(k)) x = text(k, *v);
  }
  void operator()(const std::string& k, std::filesystem::path& x, const KeyDoc&) {
    if (const ConfigValue* v = find(k)) x = text(k, *v);
  }
  void operator()(const std::string& k, std::vector<double>& x, const KeyDoc&) {
    if (const ConfigValue* v = find(k)) {
      const auto* list = std::get_if<std::vector<double>>(&v->value);
      if (!list) bad(k, *v, "a list of numbers");
      x = *list;
    }
  }
  void operator()(const std::string& k, Eigen::Vector3d& x, const KeyDoc&) {
    if (const ConfigValue* v = find(k)) {
      const auto* list = std::get_if<std::vector<double>>(&v->value);
      if (!list || list->size() != 3) bad(k, *v, "a list of three numbers [x, y, z]");
      x = Eigen::Vector3d((*list)[0], (*list)[1], (*list)[2]);
    }
  }
  template <class E>
  void choice(const std::string& k, E& x, const KeyDoc&,
              std::initializer_list<std::pair<const char*, E>> opts) {
    const ConfigValue* v = find(k);
    if (!v) return;
    const std::string t = text(k, *v);
    std::string names;
    for (const auto& [name, value] : opts) {
      if (t == name) {
        x = value;
        return;
      }
      names += (names.empty() ? "" : ", ") + std::string(name);
    }
    bad(k, *v, "one of " + names);
  }

  [[nodiscard]] std::set<std::string> used() && { return std::move(used_); }

 private:
  const ConfigValue* find(const std::string& k) {
    const auto it = cfg_.find(k);
    if (it == cfg_.end()) return nullptr;
    used_.insert(k);
    return &it->second;
  }
  [[noreturn]] static void bad(const std::string& k, const ConfigValue& v, const std::string& want) {
    throw InputError(v.origin + ": " + k + " = " + v.to_text() + ": expected " + want);
  }
  static double number(const std::string& k, const ConfigValue& v) {
    if (!v.is_number()) bad(k, v, "a number");
    return std::get<double>(v.value);
  }
  static std::string text(const std::string& k, const ConfigValue& v) {
    if (!v.is_text()) bad(k, v, "text");
    return std::get<std::string>(v.value);
  }

  const FlatConfig& cfg_;
  std::set<std::string> used_;
};

}  // namespace

std::vector<KeyInfo> list_trial_keys() {
  TrialSettings defaults;
  KeyLister lister;
  visit_trial_fields(lister, defaults);
  return lister.keys;
}

std::set<std::string> read_trial_settings(const FlatConfig& cfg, TrialSettings& t) {
  ConfigReader reader(cfg);
  visit_trial_fields(reader, t);
  return std::move(reader).used();
}

}  // namespace griplab::experiments
