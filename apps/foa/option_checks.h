// CLI11 validators for the `foa` command line's values, with the messages of
// docs/cli.md: CLI11 converts the typed option once its validator passed,
// and an error reads "command line: --steps: must be an integer in [1,
// 100000000], got 0", one line naming the option.
//
//   int steps = 10;
//   command->add_option("--steps", steps)->check(IntegerIn(1, 100'000'000));
//   std::uint64_t seed = 1;
//   command->add_option("--seed", seed)->check(Digits<std::uint64_t>());
//
// Warnings:
//  1. Number() accepts what the library then range-checks ("inf" and "nan"
//     included): --threshold -1 passes here and fails in foa::io::Solve()
//     with "must be a number >= 0", so the limits live in one place.
//  2. Use Digits<>(), never a typed unsigned option alone: CLI11 2.1 turns
//     "-1" into 2^64 - 1.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

// The number `text` spells in full (decimal or "inf", "nan"), if it does.
std::optional<double> ToNumber(std::string_view text);

// "must be a number, got 'TEXT'" unless ToNumber() reads TEXT.
CLI::Validator Number();

// A number between two bounds, each open or closed: "must be a number in
// (0, inf], got 'TEXT'".
struct Bound {
  double value;
  bool open;
};
CLI::Validator NumberIn(Bound low, Bound high);
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Any int: "must be an integer, got 'TEXT'", or "'TEXT' is too large".
CLI::Validator Integer();
// An integer in [min, max] (of int): "must be an integer in [min, max], got
// VALUE".
CLI::Validator IntegerIn(std::int64_t min, std::int64_t max);

// Decimal digits only (no sign) of a value in [0, max of Integer]:
// "must be NOUN in [0, MAX], got 'TEXT'".
CLI::Validator DigitsUpTo(std::uint64_t max, std::string_view noun);
template <typename Integer>
CLI::Validator Digits(std::string_view noun = "an integer") {
  return DigitsUpTo(std::numeric_limits<Integer>::max(), noun);
}

// One of trace, debug, info, warn, error, critical, off (spdlog's names).
CLI::Validator LogLevelName();
