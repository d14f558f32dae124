#include "policies/param_fields.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace griplab::policies::detail {
namespace {

constexpr std::size_t kMaxSuggestionDistance = 2;  ///< edits for "did you mean"

std::string join(std::span<const std::string_view> items, std::string_view separator) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += separator;
    text += items[i];
  }
  return text;
}

std::string prefixed_list(std::string_view prefix, std::span<const std::string_view> keys) {
  std::string text;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i > 0) text += ", ";
    text += prefix;
    text += keys[i];
  }
  return text;
}

/// Case-insensitive Levenshtein distance (keys are short: a small quadratic table is fine).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0U : 1U)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string format_value(double value) {
  if (std::isnan(value)) return "nan";
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string range_text(const ValidRange& range) {
  std::string text;
  if (std::isfinite(range.min)) {
    text += range.min_inclusive ? ">= " : "> ";
    text += format_value(range.min);
  }
  if (std::isfinite(range.max)) {
    if (!text.empty()) text += " and ";
    text += range.max_inclusive ? "<= " : "< ";
    text += format_value(range.max);
  } else if (range.max_inclusive) {
    text += text.empty() ? "any value, inf allowed" : " (inf allowed)";
  }
  return text.empty() ? "finite" : text;
}

std::string field_error(std::string_view prefix, std::string_view key, double value,
                        const ValidRange& range) {
  const bool infinity_allowed = std::isinf(range.max) && range.max_inclusive;
  const bool finiteness_violated =
      std::isnan(value) || (std::isinf(value) && !(value > 0.0 && infinity_allowed));
  std::string message = std::string(prefix) + std::string(key) + " = " + format_value(value) +
                        ": must be " + (finiteness_violated ? "finite and " : "");
  message += range_text(range);
  return message;
}

std::string cross_field_error(std::string_view prefix, std::string_view key, double value,
                              std::string_view relation, std::string_view other,
                              double other_value) {
  // "2 * tau_s" -> "2 * policy.tau_s": the prefix goes before the last word (the key).
  const std::size_t last_separator = other.find_last_of(" *");
  const std::size_t key_start = last_separator == std::string_view::npos ? 0 : last_separator + 1;
  return std::string(prefix) + std::string(key) + " = " + format_value(value) + ": must be " +
         std::string(relation) + " " + std::string(other.substr(0, key_start)) +
         std::string(prefix) + std::string(other.substr(key_start)) + " = " +
         format_value(other_value);
}

void throw_unknown_key(std::string_view owner, std::string_view prefix, std::string_view key,
                       std::span<const std::string_view> valid_keys) {
  std::string message =
      std::string(owner) + ": unknown parameter " + std::string(prefix) + std::string(key);
  if (const auto match = closest_key(key, valid_keys); !match.empty()) {
    message += " (did you mean " + std::string(prefix) + std::string(match) + "?)";
  }
  message += "; valid parameters: " + prefixed_list(prefix, valid_keys);
  throw std::invalid_argument(message);
}

void throw_missing_keys(std::string_view owner, std::string_view prefix,
                        std::span<const std::string_view> missing,
                        std::span<const std::string_view> valid_keys) {
  throw std::invalid_argument(std::string(owner) + ": missing parameter(s) " +
                              prefixed_list(prefix, missing) +
                              "; valid parameters: " + prefixed_list(prefix, valid_keys));
}

void throw_if_invalid(std::string_view owner, const std::vector<std::string>& errors) {
  if (errors.empty()) return;
  std::vector<std::string_view> views(errors.begin(), errors.end());
  throw std::invalid_argument(std::string(owner) + ": invalid parameters: " + join(views, "; "));
}

std::string_view closest_key(std::string_view key, std::span<const std::string_view> candidates) {
  std::string_view best;
  std::size_t best_distance = kMaxSuggestionDistance + 1;
  for (const auto candidate : candidates) {
    const std::size_t distance = edit_distance(key, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace griplab::policies::detail
