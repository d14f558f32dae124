#include "experiments/number_format.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace griplab::experiments {
namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

TEST(NumberFormat, ShortestForms) {
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(-0.0), "-0");
  EXPECT_EQ(format_number(100.0), "100");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(-2.5), "-2.5");
  EXPECT_EQ(format_number(1e-300), "1e-300");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(NumberFormat, AppendDoesNotTouchExistingText) {
  std::string text = "x=";
  append_number(text, 0.25);
  EXPECT_EQ(text, "x=0.25");
}

TEST(NumberFormat, SpecialValuesRoundTrip) {
  const double values[] = {0.0,
                           -0.0,
                           1.0,
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::lowest(),
                           std::numeric_limits<double>::epsilon(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  for (const double value : values) {
    const auto parsed = parse_number(format_number(value));
    ASSERT_TRUE(parsed.has_value()) << format_number(value);
    EXPECT_TRUE(same_bits(*parsed, value)) << format_number(value);
  }
  const auto nan = parse_number(format_number(std::nan("")));
  ASSERT_TRUE(nan.has_value());
  EXPECT_TRUE(std::isnan(*nan));
}

TEST(NumberFormat, RandomBitPatternsRoundTrip) {
  std::mt19937_64 generator(20240501);
  constexpr int kSamples = 200000;
  int checked = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double value = std::bit_cast<double>(generator());
    if (std::isnan(value)) continue;
    const std::string text = format_number(value);
    const auto parsed = parse_number(text);
    ASSERT_TRUE(parsed.has_value()) << text;
    ASSERT_TRUE(same_bits(*parsed, value)) << text;
    ++checked;
  }
  EXPECT_GT(checked, kSamples / 2);
}

TEST(NumberFormat, RandomPhysicalValuesRoundTrip) {
  // Values like the metrics: uniform on [0, 10) N, or log-uniform over many decades.
  std::mt19937_64 generator(7);
  std::uniform_real_distribution<double> uniform(0.0, 10.0);
  std::uniform_real_distribution<double> exponent(-12.0, 12.0);
  for (int i = 0; i < 100000; ++i) {
    for (const double value : {uniform(generator), std::pow(10.0, exponent(generator))}) {
      const auto parsed = parse_number(format_number(value));
      ASSERT_TRUE(parsed.has_value());
      ASSERT_TRUE(same_bits(*parsed, value)) << format_number(value);
    }
  }
}

TEST(NumberFormat, ParseRejectsWhatIsNotANumber) {
  for (const char* text : {"", " 1", "1 ", "1.5x", "+1", "abc", "1e400", "--1", "0x10"}) {
    EXPECT_FALSE(parse_number(text).has_value()) << '"' << text << '"';
  }
  EXPECT_EQ(parse_number("1e3"), 1000.0);
  EXPECT_EQ(parse_number("-0.125"), -0.125);
}

}  // namespace
}  // namespace griplab::experiments
