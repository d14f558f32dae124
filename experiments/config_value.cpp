#include "experiments/config_value.h"

#include "experiments/number_format.h"

#include <charconv>
#include <sstream>

namespace griplab::experiments {
namespace {

bool parse_double(std::string_view text, double& out) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

std::string ConfigValue::to_text() const {
  struct Visitor {
    std::string operator()(double d) const { return format_number(d); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
    std::string operator()(const std::vector<double>& v) const {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format_number(v[i]);
      return out + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

ConfigValue parse_cli_value(const std::string& text, const std::string& origin) {
  ConfigValue v;
  v.origin = origin;
  double d = 0.0;
  if (parse_double(text, d)) {
    v.value = d;
  } else if (text == "true" || text == "false") {
    v.value = text == "true";
  } else if (text.size() >= 2 && text.front() == '[' && text.back() == ']') {
    std::vector<double> list;
    std::stringstream ss(text.substr(1, text.size() - 2));
    std::string item;
    bool numeric = true;
    while (std::getline(ss, item, ',')) {
      double x = 0.0;
      if (!parse_double(item, x)) numeric = false;
      list.push_back(x);
    }
    if (numeric) {
      v.value = list;
    } else {
      v.value = text;
    }
  } else {
    std::string s = text;
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    v.value = s;
  }
  return v;
}

}  // namespace griplab::experiments
