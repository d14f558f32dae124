// `griplab list keys` states each key's valid values (experiments/trial_fields.h). Those
// statements are text beside the checks that enforce them (the specs' validate()), so this
// test holds them together: for every key whose stated range is a plain interval, a value just
// outside each bound is refused with an error naming the key, and a value on or just inside
// each bound is accepted.

#include "engine/input_error.h"
#include "experiments/experiment.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <regex>

namespace griplab::experiments {
namespace {

struct Interval {
  double min = -INFINITY;
  bool min_inclusive = false;
  double max = INFINITY;
  bool max_inclusive = false;
};

/// "> 0", ">= 1", "< 0", "(0, 0.01]", "[1, 32]"; nullopt for anything else.
std::optional<Interval> parse_interval(const std::string& text) {
  std::smatch m;
  Interval r;
  if (std::regex_match(text, m, std::regex(R"((>=|>|<=|<) (-?[0-9.e+]+))"))) {
    const double bound = std::stod(m[2]);
    if (m[1].str()[0] == '>') {
      r.min = bound;
      r.min_inclusive = m[1] == ">=";
    } else {
      r.max = bound;
      r.max_inclusive = m[1] == "<=";
    }
    return r;
  }
  if (std::regex_match(text, m, std::regex(R"(([\[(])(-?[0-9.e+]+), (-?[0-9.e+]+)([\])]))"))) {
    r.min = std::stod(m[2]);
    r.min_inclusive = m[1] == "[";
    r.max = std::stod(m[3]);
    r.max_inclusive = m[4] == "]";
    return r;
  }
  return std::nullopt;
}

/// A step just beyond `bound` (outward or inward), large enough to survive text formatting.
double nudge(double bound, double direction) {
  return bound + direction * std::max(1e-6 * std::abs(bound), 1e-9);
}

/// Keys whose bounds meet another key's check (the step count, the lift protocol), so a value
/// on the documented bound alone is refused for a different reason.
bool bounds_meet_other_checks(const std::string& key) {
  // protocol.push_N, place_s and receiver_weights: any push, place phase or receiver is
  // refused on the default experiment's pinch gripper.
  return key == "protocol.max_steps" || key == "protocol.max_sim_s" || key == "world.time_step_s" ||
         key == "protocol.push_N" || key == "protocol.place_s" || key == "protocol.receiver_weights";
}

class KeyDocs : public ::testing::Test {
 protected:
  /// Resolves a default experiment with `key = value`; the error text, or "" when accepted.
  std::string resolve_with(const std::string& key, double value) {
    const auto path = dir_.path() / "e.toml";
    std::ofstream(path) << "[experiment]\nname = \"k\"\n";
    std::ostringstream set;
    set.precision(17);
    set << key << "=" << value;
    try {
      const Experiment e(load_experiment(path, {set.str()}));
      (void)e.resolve(0);
      return "";
    } catch (const griplab::InputError& err) {
      return err.what();
    }
  }
  test::TempDir dir_;
};

TEST_F(KeyDocs, EveryKeyHasAUnitClassAndAMeaning) {
  for (const KeyInfo& k : list_trial_keys()) {
    EXPECT_FALSE(k.meaning.empty()) << k.key;
    EXPECT_FALSE(k.range.empty()) << k.key;
  }
  for (const KeyInfo& k : experiment_file_keys()) EXPECT_FALSE(k.meaning.empty()) << k.key;
}

TEST_F(KeyDocs, StatedIntervalsAreTheEnforcedOnes) {
  int checked = 0;
  for (const KeyInfo& k : list_trial_keys()) {
    const auto r = parse_interval(k.range);
    if (!r || k.key.find("[") != std::string::npos) continue;
    ++checked;
    const double lo = r->min_inclusive ? nudge(r->min, -1) : r->min;
    const double hi = r->max_inclusive ? nudge(r->max, +1) : r->max;
    if (std::isfinite(r->min)) {
      EXPECT_NE(resolve_with(k.key, lo).find(k.key), std::string::npos) << k.key << " = " << lo;
    }
    if (std::isfinite(r->max)) {
      EXPECT_NE(resolve_with(k.key, hi).find(k.key), std::string::npos) << k.key << " = " << hi;
    }
    if (bounds_meet_other_checks(k.key)) continue;
    const double lo_in = r->min_inclusive ? r->min : nudge(r->min, +1);
    const double hi_in = r->max_inclusive ? r->max : nudge(r->max, -1);
    if (std::isfinite(r->min)) {
      EXPECT_EQ(resolve_with(k.key, lo_in), "") << k.key << " = " << lo_in;
    }
    if (std::isfinite(r->max)) {
      EXPECT_EQ(resolve_with(k.key, hi_in), "") << k.key << " = " << hi_in;
    }
  }
  EXPECT_GT(checked, 50);
}

}  // namespace
}  // namespace griplab::experiments
