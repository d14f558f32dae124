#include "experiments/number_format.h"

#include <cstdint>

#include <array>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <system_error>

namespace griplab::experiments {

void append_number(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  if (std::isinf(value)) {
    out += value > 0 ? "inf" : "-inf";
    return;
  }
  // 24 characters hold the longest shortest-round-trip form, e.g. "-2.2250738585072014e-308".
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

std::string format_number(double value) {
  std::string text;
  append_number(text, value);
  return text;
}

std::optional<double> parse_number(std::string_view text) {
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto result = std::from_chars(first, last, value);
  // Rejects partial matches ("1.5x") and literals out of double's range ("1e400").
  if (result.ec != std::errc{} || result.ptr != last) return std::nullopt;
  return value;
}

std::string index_list_text(const std::vector<std::uint64_t>& values) {
  std::string text;
  for (const std::uint64_t v : values) text += (text.empty() ? "" : ", ") + std::to_string(v);
  return text;
}

std::optional<std::uint64_t> parse_uint64(std::string_view text) {
  if (text.empty() || text.size() > 20) return std::nullopt;
  std::uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (UINT64_MAX - digit) / 10) return std::nullopt;
    value = 10 * value + digit;
  }
  return value;
}

std::string format_fixed(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << value;
  return os.str();
}

}  // namespace griplab::experiments
