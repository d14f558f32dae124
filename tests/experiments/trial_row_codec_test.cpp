#include "experiments/trial_row_codec.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <string>

namespace griplab::experiments {
namespace {

/// A row with every field set to a value that differs from its default, including doubles
/// that a text round trip would lose (NaN with a payload, -0.0, a subnormal, infinity).
TrialRow full_row() {
  TrialRow row;
  row.trial = 123456789012ULL;
  row.group = std::numeric_limits<std::uint64_t>::max();  // kUnknownGroup survives
  row.seed = 0x8000000000000001ULL;
  row.object = "paper cup, \"filled\"\n\xc3\xa9";  // comma, quotes, newline, UTF-8
  row.policy = std::string("nul\0inside", 10);
  row.parameters = {{"policy.K_L", false, 1.3, ""},
                    {"object.mesh", true, 0.0, "meshes/tomato.obj"},
                    {"object.mu", false, -0.0, ""}};
  row.outcome = engine::Outcome::damaged;
  row.metrics.slipped = true;
  row.metrics.damaged = true;
  row.metrics.peak_grip_N = std::bit_cast<double>(0x7ff8000000000abcULL);  // NaN with a payload
  row.metrics.final_grip_N = -0.0;
  row.metrics.peak_contact_N = std::numeric_limits<double>::infinity();
  row.metrics.slip_mm = std::numeric_limits<double>::denorm_min();
  row.metrics.lift_mm = -1e300;
  row.metrics.sim_s = 0.1;
  row.metrics.invalid_reason = "exception: bad mesh";
  row.metrics.measures = {2.5e-5, std::numeric_limits<double>::quiet_NaN(), -0.0};
  row.wall_s = 0.123456789;
  return row;
}

std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

TEST(TrialRowCodec, RoundTripKeepsEveryFieldBitForBit) {
  const TrialRow a = full_row();
  const TrialRow b = decode_trial_row(encode_trial_row(a));
  EXPECT_EQ(b.trial, a.trial);
  EXPECT_EQ(b.group, a.group);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_EQ(b.object, a.object);
  EXPECT_EQ(b.policy, a.policy);
  ASSERT_EQ(b.parameters.size(), a.parameters.size());
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    EXPECT_EQ(b.parameters[i].key, a.parameters[i].key);
    EXPECT_EQ(b.parameters[i].is_text, a.parameters[i].is_text);
    EXPECT_EQ(bits(b.parameters[i].number), bits(a.parameters[i].number));
    EXPECT_EQ(b.parameters[i].text, a.parameters[i].text);
  }
  EXPECT_EQ(b.outcome, a.outcome);
  EXPECT_EQ(b.metrics.slipped, a.metrics.slipped);
  EXPECT_EQ(b.metrics.damaged, a.metrics.damaged);
  EXPECT_EQ(bits(b.metrics.peak_grip_N), bits(a.metrics.peak_grip_N));
  EXPECT_EQ(bits(b.metrics.final_grip_N), bits(a.metrics.final_grip_N));
  EXPECT_EQ(bits(b.metrics.peak_contact_N), bits(a.metrics.peak_contact_N));
  EXPECT_EQ(bits(b.metrics.slip_mm), bits(a.metrics.slip_mm));
  EXPECT_EQ(bits(b.metrics.lift_mm), bits(a.metrics.lift_mm));
  EXPECT_EQ(bits(b.metrics.sim_s), bits(a.metrics.sim_s));
  EXPECT_EQ(b.metrics.invalid_reason, a.metrics.invalid_reason);
  EXPECT_EQ(bits(b.wall_s), bits(a.wall_s));
  ASSERT_EQ(b.metrics.measures.size(), a.metrics.measures.size());
  for (std::size_t i = 0; i < a.metrics.measures.size(); ++i) {
    EXPECT_EQ(bits(b.metrics.measures[i]), bits(a.metrics.measures[i]));
  }
  // Encoding is a function of the row: the decoded row encodes to the same bytes.
  EXPECT_EQ(encode_trial_row(b), encode_trial_row(a));
}

TEST(TrialRowCodec, DefaultRowRoundTrips) {
  const TrialRow b = decode_trial_row(encode_trial_row(TrialRow{}));
  EXPECT_EQ(b.trial, 0u);
  EXPECT_TRUE(b.parameters.empty());
  EXPECT_EQ(b.outcome, engine::Outcome::held);
  EXPECT_EQ(encode_trial_row(b), encode_trial_row(TrialRow{}));
}

TEST(TrialRowCodec, NoGraspRoundTripsWithItsReason) {
  TrialRow a;
  a.outcome = engine::Outcome::no_grasp;
  a.metrics.no_grasp = true;
  a.metrics.invalid_reason = "no grasp: the camera saw 0 points of the object";
  const TrialRow b = decode_trial_row(encode_trial_row(a));
  EXPECT_EQ(b.outcome, engine::Outcome::no_grasp);
  EXPECT_TRUE(b.metrics.no_grasp);
  EXPECT_EQ(b.metrics.invalid_reason, a.metrics.invalid_reason);
  EXPECT_EQ(engine::classify(b.metrics), engine::Outcome::no_grasp);
}

TEST(TrialRowCodec, IntegersAreLittleEndian) {
  ByteWriter out;
  out.u64(0x0102030405060708ULL);
  const std::vector<std::uint8_t> expected = {8, 7, 6, 5, 4, 3, 2, 1};
  EXPECT_EQ(out.bytes(), expected);
}

TEST(TrialRowCodec, RowsCanBeConcatenated) {
  ByteWriter out;
  TrialRow first = full_row();
  TrialRow second = full_row();
  second.trial = 7;
  encode_trial_row(first, out);
  encode_trial_row(second, out);
  ByteReader in(out.bytes());
  EXPECT_EQ(decode_trial_row(in).trial, first.trial);
  EXPECT_EQ(decode_trial_row(in).trial, 7u);
  EXPECT_NO_THROW(in.expect_end());
}

TEST(TrialRowCodec, EveryTruncationIsAnError) {
  const std::vector<std::uint8_t> bytes = encode_trial_row(full_row());
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    EXPECT_THROW((void)decode_trial_row(std::span(bytes.data(), size)), CodecError) << size;
  }
}

TEST(TrialRowCodec, TrailingBytesAreAnError) {
  std::vector<std::uint8_t> bytes = encode_trial_row(full_row());
  bytes.push_back(0);
  EXPECT_THROW((void)decode_trial_row(bytes), CodecError);
}

TEST(TrialRowCodec, BadVersionOutcomeOrBoolIsAnError) {
  const std::vector<std::uint8_t> good = encode_trial_row(TrialRow{});
  // Default row layout: version(1) trial group seed(24) object policy(16) count(8)
  // outcome(1) slipped(1) ...
  constexpr std::size_t kOutcome = 1 + 24 + 16 + 8;
  std::vector<std::uint8_t> bad = good;
  bad[0] = 1;  // version 1 had no measures
  EXPECT_THROW((void)decode_trial_row(bad), CodecError);
  bad = good;
  bad[kOutcome] = 5;  // 0-4 are the outcomes, held to no_grasp
  EXPECT_THROW((void)decode_trial_row(bad), CodecError);
  bad = good;
  bad[kOutcome + 1] = 2;
  EXPECT_THROW((void)decode_trial_row(bad), CodecError);
}

TEST(TrialRowCodec, HugeLengthsAreRejectedWithoutAllocating) {
  {
    // The measure count is the last 8 bytes of a row without measures.
    std::vector<std::uint8_t> bytes = encode_trial_row(TrialRow{});
    for (std::size_t i = bytes.size() - 8; i < bytes.size(); ++i) bytes[i] = 0xff;
    EXPECT_THROW((void)decode_trial_row(bytes), CodecError);
  }
  std::vector<std::uint8_t> bytes = encode_trial_row(TrialRow{});
  constexpr std::size_t kParameterCount = 1 + 24 + 16;
  for (std::size_t i = 0; i < 8; ++i) bytes[kParameterCount + i] = 0xff;
  EXPECT_THROW((void)decode_trial_row(bytes), CodecError);
  bytes = encode_trial_row(TrialRow{});
  constexpr std::size_t kObjectLength = 1 + 24;
  for (std::size_t i = 0; i < 8; ++i) bytes[kObjectLength + i] = 0xff;
  EXPECT_THROW((void)decode_trial_row(bytes), CodecError);
}

}  // namespace
}  // namespace griplab::experiments
