#pragma once
// A value of an experiment file, flattened to a dotted key ("object.mass_kg"), with where it
// came from ("experiments/kl_sweep.toml:12", "--set", "assets/objects/egg.toml:4") so every
// error can name its source.

#include <map>
#include <string>
#include <variant>
#include <vector>

namespace griplab::experiments {

struct ConfigValue {
  std::variant<double, bool, std::string, std::vector<double>> value;
  std::string origin;

  [[nodiscard]] bool is_number() const { return std::holds_alternative<double>(value); }
  [[nodiscard]] bool is_text() const { return std::holds_alternative<std::string>(value); }
  /// The value as TOML-like text: 1.5, true, "egg", [0.1, 0.2].
  [[nodiscard]] std::string to_text() const;
};

/// Dotted key -> value, sorted by key.
using FlatConfig = std::map<std::string, ConfigValue>;

/// Parses the text of a `--set KEY=VALUE` value: a number, true/false, [a, b, c] or text.
[[nodiscard]] ConfigValue parse_cli_value(const std::string& text, const std::string& origin);

}  // namespace griplab::experiments
