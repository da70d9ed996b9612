#include "option_checks.h"

#include <array>
#include <charconv>
#include <limits>
#include <system_error>

#include "foa/io/commands.h"

namespace {

constexpr std::int64_t kIntMin = std::numeric_limits<int>::min();
constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();

std::string Quoted(std::string_view text) { return "'" + foa::io::OneLine(text) + "'"; }

// 0.25, 1e+06, inf: the shortest text of `value` a reader recognises.
std::string ShortNumber(double value) {
  std::array<char, 32> text{};
  const auto [end, error] = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), error == std::errc() ? end : text.data());
}

}  // namespace

std::optional<double> ToNumber(std::string_view text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

CLI::Validator Number() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        return ToNumber(text) ? "" : "must be a number, got " + Quoted(text);
      },
      "");
}

CLI::Validator NumberIn(Bound low, Bound high) {
  return CLI::Validator(
      [low, high](const std::string& text) -> std::string {
        const std::optional<double> value = ToNumber(text);
        const bool above = value && (low.open ? *value > low.value : *value >= low.value);
        const bool below = value && (high.open ? *value < high.value : *value <= high.value);
        if (above && below) return "";
        return std::string("must be a number in ") + (low.open ? "(" : "[") +
               ShortNumber(low.value) + ", " + ShortNumber(high.value) + (high.open ? ")" : "]") +
               ", got " + Quoted(text);
      },
      "");
}

CLI::Validator Integer() { return IntegerIn(kIntMin, kIntMax); }

CLI::Validator IntegerIn(std::int64_t min, std::int64_t max) {
  return CLI::Validator(
      [min, max](const std::string& text) -> std::string {
        std::int64_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool any_int = min == kIntMin && max == kIntMax;
        if (error == std::errc::result_out_of_range || (any_int && (value < min || value > max))) {
          return Quoted(text) + " is too large";
        }
        if (error != std::errc() || end != text.data() + text.size()) {
          return "must be an integer, got " + Quoted(text);
        }
        if (value < min || value > max) {
          return "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                 "], got " + std::to_string(value);
        }
        return "";
      },
      "");
}

CLI::Validator DigitsUpTo(std::uint64_t max, std::string_view noun) {
  return CLI::Validator(
      [max, noun = std::string(noun)](const std::string& text) -> std::string {
        std::uint64_t value = 0;
        // An unsigned from_chars takes no sign at all.
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error != std::errc() || end != text.data() + text.size() || value > max) {
          return "must be " + noun + " in [0, " + std::to_string(max) + "], got " + Quoted(text);
        }
        return "";
      },
      "");
}

CLI::Validator LogLevelName() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        static constexpr std::array<std::string_view, 7> kLevels = {
            "trace", "debug", "info", "warn", "error", "critical", "off"};
        for (std::string_view level : kLevels) {
          if (text == level) return "";
        }
        return "unknown level " + Quoted(text) +
               " (known: trace, debug, info, warn, error, critical, off)";
      },
      "");
}
