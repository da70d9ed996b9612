// YamlReader: typed, located access to a YAML document (yaml-cpp), for the
// scenario files of the demo and the experiments. Every bad field becomes
// one foa::InputError whose what() names the file, the line and the field:
//
//   scenarios/demo.yaml:12: /cameras/3/fov_deg: must be in (0, 360], got 400
//
//   YamlReader root = YamlReader::Parse(text, "scenarios/demo.yaml");
//   root.RejectUnknownKeys({"steps", "cameras"});
//   int steps = root.Child("steps").Integer(1, 1'000'000);
//   for (const YamlReader& camera : root.Child("cameras").Elements()) { ... }
//
// Warnings:
//  1. Line numbers are 1-based, of the value (or of the map that lacks a
//     required key).
//  2. Unknown keys and repeated keys are errors (RejectUnknownKeys), so a
//     misspelt or doubled field is never silently ignored.
//  3. Numbers may be +-infinity (`.inf`), never NaN; integers are plain
//     decimal digits (at most 18), never octal or hex.
//  4. Keys and values quoted in messages have control characters replaced,
//     so every error is one line.
//  5. Lengths are bounded: a point's coordinates and a Positive() number are
//     at most kMaxLength in magnitude, so that what a run derives from them
//     (a region's size, a squared distance, a sum of squared errors over
//     every target and step) stays far from overflowing a double.
//  6. Aliases (`*name`) are errors, at their line: one alias stands for a
//     whole list, so a file of 2 MB that repeats an alias of a polygon of
//     20,000 vertices 100,000 times would be read as 2 x 10^9 vertices.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foa/geometry.h"

namespace foa::simulation::internal {

// A number as messages show it: "0.31", "1e-06", "inf".
std::string FormatNumber(double value);
// A point as messages show it: "[41, 15]".
std::string FormatPoint(const Vec2& point);

// The largest coordinate, length, speed or noise level a scenario may give,
// in its unit (m, m/s, ...): 10^9. Its square, 10^18, summed over 10^14
// target-steps (10^6 targets, 10^8 steps) is 10^32.
inline constexpr double kMaxLength = 1e9;

class YamlReader {
 public:
  // The document in `text`; a syntax error throws InputError with its line.
  // An empty document is an error ("empty scenario").
  static YamlReader Parse(const std::string& text, const std::string& source);

  // The JSON-pointer-like path of this node, e.g. "/cameras/3/fov_deg"
  // ("" for the root).
  const std::string& path() const { return path_; }
  int line() const;

  bool IsMap() const { return node_.IsMap(); }
  bool Has(std::string_view key) const;
  // A required key of this map: absent → "missing field '<key>'".
  YamlReader Child(std::string_view key) const;
  // An optional key: nullopt when absent (or null).
  std::optional<YamlReader> Find(std::string_view key) const;
  // The elements of a sequence (this node must be one).
  std::vector<YamlReader> Elements() const;
  // A map's entries in the file's order: the key (a reader at the key, for
  // errors about it) and its value. A repeated key is an error.
  struct Entry;
  std::vector<Entry> Entries() const;
  // Every key of this map must be in `known`; otherwise the error names the
  // unknown key and lists the known ones.
  void RejectUnknownKeys(std::initializer_list<std::string_view> known) const;

  // Scalars. Number() refuses NaN (infinities pass; Positive() refuses
  // them); ranges are closed [min, max].
  double Number() const;
  double Number(double min, double max) const;
  // A number <= max: "must be at most <max>" above it.
  double NumberAtMost(double max) const;
  // A number in (0, kMaxLength]: a length, a speed, a noise level.
  double Positive() const;
  long long Integer(long long min, long long max) const;
  // A seed: decimal digits, 0 to 2^64 - 1.
  std::uint64_t Seed() const;
  std::string String() const;
  // A point [x, y] of two numbers in [-kMaxLength, kMaxLength].
  Vec2 Point() const;
  // One of `choices`; otherwise the error lists them.
  std::string Choice(std::initializer_list<std::string_view> choices) const;

  // Throws InputError("<source>:<line>", path(), message).
  [[noreturn]] void Fail(const std::string& message) const;

 private:
  YamlReader(YAML::Node node, std::string source, std::string path, int line);

  YAML::Node node_;
  std::string source_;
  std::string path_;
  int line_;  // 1-based; of the parent map for a missing key
};

struct YamlReader::Entry {
  std::string key;
  YamlReader at_key;
  YamlReader value;
};

}  // namespace foa::simulation::internal
