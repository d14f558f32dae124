#include "experiments/trial_row_codec.h"

#include <bit>

namespace griplab::experiments {
namespace {

constexpr std::uint8_t kFormatVersion = 2;  // 2: measures after wall_s

}  // namespace

void ByteWriter::u64(std::uint64_t value) {
  for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(value >> (8 * i)));
}

void ByteWriter::f64(double value) { u64(std::bit_cast<std::uint64_t>(value)); }

void ByteWriter::text(std::string_view value) {
  u64(value.size());
  bytes_.insert(bytes_.end(), value.begin(), value.end());
}

std::span<const std::uint8_t> ByteReader::take(std::size_t count) {
  if (count > remaining()) {
    throw CodecError("trial row codec: needs " + std::to_string(count) + " more bytes at offset " +
                     std::to_string(offset_) + ", has " + std::to_string(remaining()));
  }
  const std::span<const std::uint8_t> out = bytes_.subspan(offset_, count);
  offset_ += count;
  return out;
}

std::uint8_t ByteReader::u8() { return take(1)[0]; }

std::uint64_t ByteReader::u64() {
  const std::span<const std::uint8_t> b = take(8);
  std::uint64_t value = 0;
  for (int i = 0; i < 8; ++i) value |= std::uint64_t{b[static_cast<std::size_t>(i)]} << (8 * i);
  return value;
}

double ByteReader::f64() { return std::bit_cast<double>(u64()); }

bool ByteReader::boolean() {
  const std::uint8_t value = u8();
  if (value > 1) {
    throw CodecError("trial row codec: bool byte " + std::to_string(value) + " at offset " +
                     std::to_string(offset_ - 1) + ", expected 0 or 1");
  }
  return value == 1;
}

std::string ByteReader::text() {
  const std::uint64_t size = u64();
  if (size > remaining()) {
    throw CodecError("trial row codec: string of " + std::to_string(size) + " bytes at offset " +
                     std::to_string(offset_ - 8) + ", only " + std::to_string(remaining()) +
                     " left");
  }
  const std::span<const std::uint8_t> b = take(static_cast<std::size_t>(size));
  return {b.begin(), b.end()};
}

void ByteReader::expect_end() const {
  if (remaining() != 0) {
    throw CodecError("trial row codec: " + std::to_string(remaining()) +
                     " trailing bytes after offset " + std::to_string(offset_));
  }
}

void encode_trial_row(const TrialRow& row, ByteWriter& out) {
  out.u8(kFormatVersion);
  out.u64(row.trial);
  out.u64(row.group);
  out.u64(row.seed);
  out.text(row.object);
  out.text(row.policy);
  out.u64(row.parameters.size());
  for (const ParameterValue& p : row.parameters) {
    out.text(p.key);
    out.boolean(p.is_text);
    out.f64(p.number);
    out.text(p.text);
  }
  out.u8(static_cast<std::uint8_t>(row.outcome));
  const engine::TrialMetrics& m = row.metrics;
  out.boolean(m.slipped);
  out.boolean(m.damaged);
  out.f64(m.peak_grip_N);
  out.f64(m.final_grip_N);
  out.f64(m.peak_contact_N);
  out.f64(m.slip_mm);
  out.f64(m.lift_mm);
  out.f64(m.sim_s);
  out.text(m.invalid_reason);
  out.f64(row.wall_s);
  out.u64(m.measures.size());
  for (const double value : m.measures) out.f64(value);
}

TrialRow decode_trial_row(ByteReader& in) {
  if (const std::uint8_t version = in.u8(); version != kFormatVersion) {
    throw CodecError("trial row codec: format version " + std::to_string(version) + ", expected " +
                     std::to_string(kFormatVersion));
  }
  TrialRow row;
  row.trial = in.u64();
  row.group = in.u64();
  row.seed = in.u64();
  row.object = in.text();
  row.policy = in.text();
  const std::uint64_t count = in.u64();
  // Each parameter takes at least 25 bytes: refuse a count the bytes cannot hold before
  // reserving memory for it.
  constexpr std::uint64_t kMinParameterBytes = 8 + 1 + 8 + 8;
  if (count > in.remaining() / kMinParameterBytes) {
    throw CodecError("trial row codec: " + std::to_string(count) + " parameters in " +
                     std::to_string(in.remaining()) + " bytes");
  }
  row.parameters.resize(static_cast<std::size_t>(count));
  for (ParameterValue& p : row.parameters) {
    p.key = in.text();
    p.is_text = in.boolean();
    p.number = in.f64();
    p.text = in.text();
  }
  const std::uint8_t outcome = in.u8();
  if (outcome > static_cast<std::uint8_t>(engine::Outcome::no_grasp)) {
    throw CodecError("trial row codec: outcome " + std::to_string(outcome) + ", expected 0-4");
  }
  row.outcome = static_cast<engine::Outcome>(outcome);
  engine::TrialMetrics& m = row.metrics;
  m.slipped = in.boolean();
  m.damaged = in.boolean();
  m.peak_grip_N = in.f64();
  m.final_grip_N = in.f64();
  m.peak_contact_N = in.f64();
  m.slip_mm = in.f64();
  m.lift_mm = in.f64();
  m.sim_s = in.f64();
  m.invalid_reason = in.text();
  m.no_grasp = row.outcome == engine::Outcome::no_grasp;
  row.wall_s = in.f64();
  const std::uint64_t measures = in.u64();
  if (measures > in.remaining() / 8) {
    throw CodecError("trial row codec: " + std::to_string(measures) + " measures in " +
                     std::to_string(in.remaining()) + " bytes");
  }
  m.measures.resize(static_cast<std::size_t>(measures));
  for (double& value : m.measures) value = in.f64();
  return row;
}

std::vector<std::uint8_t> encode_trial_row(const TrialRow& row) {
  ByteWriter out;
  encode_trial_row(row, out);
  return out.take();
}

TrialRow decode_trial_row(std::span<const std::uint8_t> bytes) {
  ByteReader in(bytes);
  TrialRow row = decode_trial_row(in);
  in.expect_end();
  return row;
}

}  // namespace griplab::experiments
