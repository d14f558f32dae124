#pragma once
// Numbers in text outputs that read back exactly (SPEC §6: "Numbers are written so they read
// back exactly").
//
// A double is written as the shortest decimal string that parses back to the same bits
// (std::to_chars, round-trip shortest): 0.1 -> "0.1", 100.0 -> "100", 1e-300 -> "1e-300",
// -0.0 -> "-0". The non-finite values are "nan", "inf" and "-inf" (the sign of a NaN is not kept).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace griplab::experiments {

/// The shortest text that parse_number() turns back into exactly `value`.
[[nodiscard]] std::string format_number(double value);

/// `value` rounded to `digits` decimals for tables a person reads ("–" for NaN and infinities);
/// not for files read back (those take format_number).
[[nodiscard]] std::string format_fixed(double value, int digits);

/// Appends format_number(value) to `out` without a temporary string (for hot report loops).
void append_number(std::string& out, double value);

/// "0, 10, 20": trial indices (or other counts) for messages and titles.
[[nodiscard]] std::string index_list_text(const std::vector<std::uint64_t>& values);

/// Parses text written by format_number() (or any decimal / scientific literal, "nan", "inf",
/// "-inf"). The whole of `text` must be the number: no spaces, no leading '+'.
/// Returns nullopt if it is not a number.
[[nodiscard]] std::optional<double> parse_number(std::string_view text);

/// Every character of `text` a decimal digit, read as an unsigned 64-bit integer exactly;
/// nullopt for anything else (a sign, a point, an exponent, hex, spaces, empty text, or a
/// value above 2^64 - 1).
[[nodiscard]] std::optional<std::uint64_t> parse_uint64(std::string_view text);

}  // namespace griplab::experiments
