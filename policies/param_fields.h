#pragma once
// Field tables for parameter structs (STYLE habit 3: one field list per config struct).
//
// Every parameter struct of policies/ is a plain struct of doubles with defaults in its member
// initializers, plus one table, `static constexpr auto fields()`, that lists each field once:
// its key, the member it names, its unit, a one-line description and its valid range. That one
// table drives
//   - validation      (`check_fields`: every out-of-range field, by dotted key),
//   - parsing         (`params_from_values`: a flat key -> value map, unknown keys rejected),
//   - echoing         (`params_to_values`: the resolved values, for results and reports),
//   - documentation   (`describe_params`: key, default, unit, description, range),
// so there is no second list of strings to drift. Defaults are read from `Params{}`.
//
// Errors are caller/user errors and throw std::invalid_argument whose message names the dotted
// key, the bad value and what was expected, e.g. "policy.K_L = -1: must be > 0".

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace griplab::policies {

/// Parameter values by key, without the dotted prefix: {"K_L": 1.3, "tau_s": 0.05}.
using ParamValues = std::map<std::string, double, std::less<>>;

/// What `params_from_values` does with a field the caller did not give.
enum class MissingKeys {
  use_defaults,  ///< take the default of `Params{}`
  reject,        ///< throw, listing the missing keys
};

/// The interval of valid values of one field. NaN is never valid; +inf is valid only when
/// `max` is +inf and `max_inclusive` (e.g. "no ceiling").
struct ValidRange {
  double min = -std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  double max = std::numeric_limits<double>::infinity();
  bool max_inclusive = false;

  [[nodiscard]] constexpr bool contains(double value) const {
    const bool above = value > min || (min_inclusive && value == min);
    const bool below = value < max || (max_inclusive && value == max);
    return above && below;  // both false for NaN
  }

  /// (0, inf): finite and > 0.
  static constexpr ValidRange positive() { return {0.0, false, kInf, false}; }
  /// [0, inf): finite and >= 0.
  static constexpr ValidRange non_negative() { return {0.0, true, kInf, false}; }
  /// (0, inf]: > 0, +inf allowed.
  static constexpr ValidRange positive_or_infinite() { return {0.0, false, kInf, true}; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

/// One row of a parameter struct's field table.
template <class Params>
struct ParamField {
  std::string_view key;          ///< name after the prefix, e.g. "K_L"
  double Params::*member;        ///< the field it names
  std::string_view unit;         ///< SI unit, "1" when dimensionless
  std::string_view description;  ///< one line
  ValidRange range;              ///< valid values, checked by `check_fields`
};

/// A parameter struct with a field table and a dotted-key prefix ("policy.").
template <class P>
concept ParamStruct = requires(const P& params) {
  { P::kKeyPrefix } -> std::convertible_to<std::string_view>;
  { P::fields()[0] } -> std::convertible_to<ParamField<P>>;
  { params.validate() } -> std::same_as<std::vector<std::string>>;
};

/// One field described for listings (`griplab list policies`) and documentation.
struct ParamInfo {
  std::string key;  ///< without prefix
  double default_value = 0.0;
  std::string unit;
  std::string description;
  std::string valid_range;  ///< e.g. "> 0", ">= 0"
};

namespace detail {
/// Shortest text that reads back to the same double ("0.05", "-1", "inf", "nan").
[[nodiscard]] std::string format_value(double value);
/// "> 0", ">= 0", "> 0 and < 1": the bounds of `range` (finiteness implied by "must be").
[[nodiscard]] std::string range_text(const ValidRange& range);
/// "policy.K_L = -1: must be > 0" (and "must be finite and > 0" for a non-finite value).
[[nodiscard]] std::string field_error(std::string_view prefix, std::string_view key, double value,
                                      const ValidRange& range);
/// "policy.grip_max_N = 0.3: must be >= policy.initial_grip_N = 0.5": a check between fields.
/// `relation` is e.g. ">=", `other` the other side's text without prefix ("initial_grip_N",
/// "2 * tau_s"): the prefix is put in front of it.
[[nodiscard]] std::string cross_field_error(std::string_view prefix, std::string_view key,
                                            double value, std::string_view relation,
                                            std::string_view other, double other_value);
/// Throws std::invalid_argument for a key not in `valid_keys` (with a close match if any).
[[noreturn]] void throw_unknown_key(std::string_view owner, std::string_view prefix,
                                    std::string_view key,
                                    std::span<const std::string_view> valid_keys);
/// Throws std::invalid_argument listing `missing` and the valid keys.
[[noreturn]] void throw_missing_keys(std::string_view owner, std::string_view prefix,
                                     std::span<const std::string_view> missing,
                                     std::span<const std::string_view> valid_keys);
/// "load_grip_filter: invalid parameters: e1; e2" (no-op when `errors` is empty).
void throw_if_invalid(std::string_view owner, const std::vector<std::string>& errors);
/// The close match of `key` among `candidates` (case-insensitive edit distance <= 2), or "".
[[nodiscard]] std::string_view closest_key(std::string_view key,
                                           std::span<const std::string_view> candidates);

template <ParamStruct P>
[[nodiscard]] auto field_keys() {
  constexpr auto fields = P::fields();
  std::array<std::string_view, fields.size()> keys{};
  for (std::size_t i = 0; i < fields.size(); ++i) keys[i] = fields[i].key;
  return keys;
}
}  // namespace detail

/// Every field of `params` outside its valid range, as "prefix.key = value: must be ...".
template <ParamStruct P>
[[nodiscard]] std::vector<std::string> check_fields(const P& params) {
  std::vector<std::string> errors;
  for (const auto& field : P::fields()) {
    const double value = params.*field.member;
    if (!field.range.contains(value)) {
      errors.push_back(detail::field_error(P::kKeyPrefix, field.key, value, field.range));
    }
  }
  return errors;
}

/// Builds a `P` from a flat key -> value map. Unknown keys always throw (listing the valid
/// keys); missing keys take their defaults or throw, as `missing` says. Does not validate the
/// values: the policy's constructor does (or call `validate()`).
template <ParamStruct P>
[[nodiscard]] P params_from_values(const ParamValues& values, MissingKeys missing,
                                   std::string_view owner) {
  const auto keys = detail::field_keys<P>();
  for (const auto& [key, value] : values) {
    bool known = false;
    for (const auto& valid : keys) known = known || key == valid;
    if (!known) detail::throw_unknown_key(owner, P::kKeyPrefix, key, keys);
  }
  P params{};
  std::vector<std::string_view> absent;
  for (const auto& field : P::fields()) {
    if (const auto it = values.find(field.key); it != values.end()) {
      params.*field.member = it->second;
    } else {
      absent.push_back(field.key);
    }
  }
  if (missing == MissingKeys::reject && !absent.empty()) {
    detail::throw_missing_keys(owner, P::kKeyPrefix, absent, keys);
  }
  return params;
}

/// Every field of `params` by key (no prefix), for echoing the resolved configuration.
template <ParamStruct P>
[[nodiscard]] ParamValues params_to_values(const P& params) {
  ParamValues values;
  for (const auto& field : P::fields()) values.emplace(field.key, params.*field.member);
  return values;
}

/// The field table of `P` with defaults, in table order.
template <ParamStruct P>
[[nodiscard]] std::vector<ParamInfo> describe_params() {
  const P defaults{};
  std::vector<ParamInfo> infos;
  for (const auto& field : P::fields()) {
    infos.push_back({std::string(field.key), defaults.*field.member, std::string(field.unit),
                     std::string(field.description), detail::range_text(field.range)});
  }
  return infos;
}

}  // namespace griplab::policies
