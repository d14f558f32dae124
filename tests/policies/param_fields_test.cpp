// Tests policies/param_fields: the field-table machinery behind every parameter struct.

#include "policies/param_fields.h"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace griplab::policies {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A parameter struct made for the test.
struct ToyParams {
  static constexpr std::string_view kKeyPrefix = "toy.";
  double gain = 2.0;
  double offset_N = 0.0;
  double ceiling_N = kInf;
  static constexpr auto fields() {
    using P = ToyParams;
    return std::array{
        ParamField<P>{"gain", &P::gain, "1", "a gain", ValidRange::positive()},
        ParamField<P>{"offset_N", &P::offset_N, "N", "an offset", ValidRange::non_negative()},
        ParamField<P>{"ceiling_N", &P::ceiling_N, "N", "a ceiling",
                      ValidRange::positive_or_infinite()},
    };
  }
  [[nodiscard]] std::vector<std::string> validate() const { return check_fields(*this); }
};

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(ParamFieldsTest, ValidRangeContains) {
  EXPECT_TRUE(ValidRange::positive().contains(1e-300));
  EXPECT_FALSE(ValidRange::positive().contains(0.0));
  EXPECT_FALSE(ValidRange::positive().contains(kInf));
  EXPECT_FALSE(ValidRange::positive().contains(kNaN));
  EXPECT_TRUE(ValidRange::non_negative().contains(0.0));
  EXPECT_FALSE(ValidRange::non_negative().contains(-1e-300));
  EXPECT_TRUE(ValidRange::positive_or_infinite().contains(kInf));
  EXPECT_FALSE(ValidRange::positive_or_infinite().contains(kNaN));
}

TEST(ParamFieldsTest, FormatsValuesSoTheyReadBack) {
  EXPECT_EQ(detail::format_value(-1.0), "-1");
  EXPECT_EQ(detail::format_value(0.05), "0.05");
  EXPECT_EQ(detail::format_value(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(detail::format_value(kInf), "inf");
  EXPECT_EQ(detail::format_value(kNaN), "nan");
}

TEST(ParamFieldsTest, CheckFieldsReportsEveryBadField) {
  ToyParams p;
  p.gain = -1.0;
  p.offset_N = kNaN;
  p.ceiling_N = 0.0;
  const auto errors = p.validate();
  ASSERT_EQ(errors.size(), 3U);
  EXPECT_EQ(errors[0], "toy.gain = -1: must be > 0");
  EXPECT_EQ(errors[1], "toy.offset_N = nan: must be finite and >= 0");
  EXPECT_EQ(errors[2], "toy.ceiling_N = 0: must be > 0 (inf allowed)");
  EXPECT_TRUE(ToyParams{}.validate().empty());
}

TEST(ParamFieldsTest, ParsesValuesAndTakesDefaults) {
  const auto p = params_from_values<ToyParams>({{"gain", 3.5}}, MissingKeys::use_defaults, "toy");
  EXPECT_EQ(p.gain, 3.5);
  EXPECT_EQ(p.offset_N, 0.0);
  EXPECT_EQ(p.ceiling_N, kInf);
}

TEST(ParamFieldsTest, RejectsUnknownKeysListingValidOnes) {
  const auto message = error_of([] {
    (void)params_from_values<ToyParams>({{"gian", 3.5}}, MissingKeys::use_defaults, "toy");
  });
  EXPECT_EQ(message,
            "toy: unknown parameter toy.gian (did you mean toy.gain?); valid parameters: "
            "toy.gain, toy.offset_N, toy.ceiling_N");
  const auto far = error_of([] {
    (void)params_from_values<ToyParams>({{"zzzzzz", 1.0}}, MissingKeys::use_defaults, "toy");
  });
  EXPECT_EQ(far.find("did you mean"), std::string::npos);
}

TEST(ParamFieldsTest, RejectsMissingKeysWhenAsked) {
  const auto message = error_of([] {
    (void)params_from_values<ToyParams>({{"gain", 1.0}}, MissingKeys::reject, "toy");
  });
  EXPECT_EQ(message,
            "toy: missing parameter(s) toy.offset_N, toy.ceiling_N; valid parameters: "
            "toy.gain, toy.offset_N, toy.ceiling_N");
  EXPECT_NO_THROW((void)params_from_values<ToyParams>(
      {{"gain", 1.0}, {"offset_N", 0.1}, {"ceiling_N", 9.0}}, MissingKeys::reject, "toy"));
}

TEST(ParamFieldsTest, EchoRoundTripsAndDescribesDefaults) {
  ToyParams p;
  p.gain = 0.1 + 0.2;
  const auto values = params_to_values(p);
  EXPECT_EQ(values.size(), 3U);
  const auto back = params_from_values<ToyParams>(values, MissingKeys::reject, "toy");
  EXPECT_EQ(back.gain, p.gain);
  EXPECT_EQ(back.ceiling_N, kInf);

  const auto infos = describe_params<ToyParams>();
  ASSERT_EQ(infos.size(), 3U);
  EXPECT_EQ(infos[0].key, "gain");
  EXPECT_EQ(infos[0].default_value, 2.0);
  EXPECT_EQ(infos[0].unit, "1");
  EXPECT_EQ(infos[0].valid_range, "> 0");
  EXPECT_EQ(infos[1].valid_range, ">= 0");
  EXPECT_EQ(infos[2].default_value, kInf);
}

TEST(ParamFieldsTest, ThrowIfInvalidJoinsErrors) {
  EXPECT_NO_THROW(detail::throw_if_invalid("toy", {}));
  EXPECT_EQ(error_of([] { detail::throw_if_invalid("toy", {"a = 1: bad", "b = 2: bad"}); }),
            "toy: invalid parameters: a = 1: bad; b = 2: bad");
}

}  // namespace
}  // namespace griplab::policies
