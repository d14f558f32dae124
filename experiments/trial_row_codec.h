#pragma once
// A TrialRow as bytes, to send finished trials between processes (experiments/mpi_runner.h).
//
// Format (version 1): a version byte, then every TrialRow field in declaration order.
// Integers are fixed-width little-endian; a double is its IEEE-754 bit pattern as a uint64
// (so NaN payloads, infinities and -0.0 survive bit for bit); a bool is one byte 0 or 1; a
// string is its byte length as uint64 then its bytes; a vector is its length as uint64 then
// its elements; Outcome is one byte (its enumerator's value).
//
// Both ends are the same build of griplab; the version byte only catches a mix-up early.
// A field added to TrialRow must be added here too (the round-trip test sets every field).

#include "experiments/trial_row.h"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace griplab::experiments {

/// Thrown when bytes are not a well-formed encoding (truncated, trailing bytes, bad version,
/// out-of-range enum or bool).
class CodecError final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Appends fixed-width little-endian values to a byte buffer.
class ByteWriter final {
 public:
  void u8(std::uint8_t value) { bytes_.push_back(value); }
  void u64(std::uint64_t value);
  void f64(double value);
  void boolean(bool value) { u8(value ? 1 : 0); }
  void text(std::string_view value);

  [[nodiscard]] const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  [[nodiscard]] std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Reads what ByteWriter wrote, in the same order; throws CodecError past the end.
class ByteReader final {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  [[nodiscard]] std::uint8_t u8();
  [[nodiscard]] std::uint64_t u64();
  [[nodiscard]] double f64();
  [[nodiscard]] bool boolean();
  [[nodiscard]] std::string text();

  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - offset_; }
  /// Throws CodecError unless every byte has been read.
  void expect_end() const;

 private:
  std::span<const std::uint8_t> take(std::size_t count);

  std::span<const std::uint8_t> bytes_;
  std::size_t offset_ = 0;
};

/// Appends the encoding of `row` to `out`.
void encode_trial_row(const TrialRow& row, ByteWriter& out);
/// Reads one row written by encode_trial_row. Throws CodecError if malformed.
[[nodiscard]] TrialRow decode_trial_row(ByteReader& in);

/// The bytes of one row alone.
[[nodiscard]] std::vector<std::uint8_t> encode_trial_row(const TrialRow& row);
/// Decodes bytes that hold exactly one row. Throws CodecError if malformed or longer.
[[nodiscard]] TrialRow decode_trial_row(std::span<const std::uint8_t> bytes);

}  // namespace griplab::experiments
