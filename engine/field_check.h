#pragma once
// Small helpers for the validate() functions of the spec structs: each failed check appends
// "<prefix>.<key> = <value>: <expected>" to a list, so every bad field is reported at once.

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace griplab::engine {

/// The problems as one line, "a; b; c" (for an InputError that lists every bad field).
[[nodiscard]] inline std::string join_problems(const std::vector<std::string>& problems) {
  std::string out;
  for (std::size_t i = 0; i < problems.size(); ++i) out += (i ? "; " : "") + problems[i];
  return out;
}

class FieldCheck final {
 public:
  explicit FieldCheck(std::string prefix) : prefix_(std::move(prefix)) {}

  /// Records a problem unless `ok`.
  void require(bool ok, const std::string& key, double value, const std::string& expected) {
    if (ok && std::isfinite(value)) return;
    std::ostringstream os;
    os << prefix_ << "." << key << " = " << value << ": " << expected;
    problems_.push_back(os.str());
  }
  void positive(const std::string& key, double value) { require(value > 0.0, key, value, "must be > 0"); }
  void non_negative(const std::string& key, double value) {
    require(value >= 0.0, key, value, "must be >= 0");
  }

  [[nodiscard]] std::vector<std::string> problems() && { return std::move(problems_); }

 private:
  std::string prefix_;
  std::vector<std::string> problems_;
};

}  // namespace griplab::engine
