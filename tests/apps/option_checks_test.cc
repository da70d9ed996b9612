// The command line's value checks (apps/foa/option_checks.h) inside a real
// CLI11 parser: what passes converts to the typed option, what fails is one
// ValidationError naming the option, in docs/cli.md's words.
#include "option_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace {

// Parses `--value TEXT` into a `Value` option checked by `check`; the
// error's what() when CLI11 refuses it, else "".
template <typename Value>
std::string Parse(const CLI::Validator& check, const std::string& text, Value* value) {
  CLI::App app;
  app.add_option("--value", *value)->check(check);
  std::vector<std::string> arguments = {text, "--value"};  // CLI11 reads them from the back
  try {
    app.parse(arguments);
  } catch (const CLI::ParseError& error) {
    return error.what();
  }
  return "";
}

TEST(OptionChecksTest, NumbersConvertInFullAndInfinityToo) {
  double value = 0;
  EXPECT_EQ(Parse(Number(), "2.5", &value), "");
  EXPECT_EQ(value, 2.5);
  EXPECT_EQ(Parse(Number(), "1e-3", &value), "");
  EXPECT_EQ(value, 1e-3);
  EXPECT_EQ(Parse(Number(), "inf", &value), "");
  EXPECT_EQ(value, std::numeric_limits<double>::infinity());
  // NaN passes: the library refuses it with the option's range.
  EXPECT_EQ(Parse(Number(), "nan", &value), "");
  EXPECT_TRUE(std::isnan(value));
  for (const char* bad : {"abc", "2.5x", " 2", "1e999", "0x10"}) {
    EXPECT_EQ(Parse(Number(), bad, &value),
              "--value: must be a number, got '" + std::string(bad) + "'");
  }
}

TEST(OptionChecksTest, IntegersAndTheirRange) {
  int value = 0;
  EXPECT_EQ(Parse(Integer(), "-4", &value), "");
  EXPECT_EQ(value, -4);
  EXPECT_EQ(Parse(Integer(), "2.5", &value), "--value: must be an integer, got '2.5'");
  EXPECT_EQ(Parse(Integer(), "four", &value), "--value: must be an integer, got 'four'");
  EXPECT_EQ(Parse(Integer(), "99999999999", &value), "--value: '99999999999' is too large");
  EXPECT_EQ(Parse(IntegerIn(1, 10), "7", &value), "");
  EXPECT_EQ(value, 7);
  EXPECT_EQ(Parse(IntegerIn(1, 10), "0", &value), "--value: must be an integer in [1, 10], got 0");
  EXPECT_EQ(Parse(IntegerIn(3, 4), "5", &value), "--value: must be an integer in [3, 4], got 5");
}

TEST(OptionChecksTest, SeedsAreDigitsUpToTheLargestUnsigned) {
  std::uint64_t seed = 7;
  EXPECT_EQ(Parse(Digits<std::uint64_t>(), "0", &seed), "");
  EXPECT_EQ(seed, 0u);
  EXPECT_EQ(Parse(Digits<std::uint64_t>(), "18446744073709551615", &seed), "");
  EXPECT_EQ(seed, std::numeric_limits<std::uint64_t>::max());
  // "-1" would be 2^64 - 1 to CLI11 alone.
  for (const char* bad : {"-1", "+1", "18446744073709551616", "1e3", "7x"}) {
    EXPECT_EQ(
        Parse(Digits<std::uint64_t>(), bad, &seed),
        "--value: must be an integer in [0, 18446744073709551615], got '" + std::string(bad) + "'");
  }
  std::int64_t bytes = 0;
  EXPECT_EQ(Parse(Digits<std::int64_t>("a number of bytes"), "9223372036854775808", &bytes),
            "--value: must be a number of bytes in [0, 9223372036854775807], got "
            "'9223372036854775808'");
}

TEST(OptionChecksTest, LogLevelsAreSpdlogsNames) {
  std::string level;
  for (const char* name : {"trace", "debug", "info", "warn", "error", "critical", "off"}) {
    EXPECT_EQ(Parse(LogLevelName(), name, &level), "") << name;
  }
  EXPECT_EQ(Parse(LogLevelName(), "loud", &level),
            "--value: unknown level 'loud' (known: trace, debug, info, warn, error, critical, "
            "off)");
}

TEST(OptionChecksTest, ToNumberReadsTheWholeText) {
  EXPECT_EQ(ToNumber("0.25"), 0.25);
  EXPECT_FALSE(ToNumber(""));
  EXPECT_FALSE(ToNumber("0.25 "));
}

}  // namespace
