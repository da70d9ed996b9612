// Private to foa::io: the JSON parsing and field reading that the instance
// and assignment readers share.
//
// ParseDocument() runs nlohmann's SAX parser with a handler that builds an
// ordinary nlohmann::json tree while it tracks the JSON pointer of the value
// being read, so every error names where it happened. It also
//  * limits nesting to kMaxNesting levels (the parser itself is iterative;
//    the limit keeps our readers and messages sane on hostile input),
//  * rejects duplicate object keys and numbers that overflow a double
//    (1e999 would otherwise become +inf; JSON has no infinity),
//  * streams array members of the top-level object, if asked: each of their
//    elements is built alone, handed to a callback and dropped, so a file of
//    10^6 tracks or sensors never holds a 10^6-element tree (a JSON tree
//    takes about ten times the bytes of its text).
//
// JsonReader then reads typed fields from the tree, throwing InputError with
// the field's pointer and a one-line message.
#pragma once

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "foa/geometry.h"

namespace foa::io::internal {

using Json = nlohmann::json;

// The deepest nesting of arrays and objects a document may have.
inline constexpr int kMaxNesting = 64;

// RFC 6901 pointer of `key` / `index` under `parent` ("" is the root).
std::string ChildPointer(std::string_view parent, std::string_view key);
std::string ChildPointer(std::string_view parent, std::size_t index);

// `text` with control characters escaped, so a message stays one line, and
// cut to `max_length` characters (then "..." follows).
std::string Printable(std::string_view text, std::size_t max_length = 80);

// A top-level array member whose elements go to `on_element` one by one
// (element value, its index) instead of into the tree. The tree keeps an
// empty array under `key`, so "present and an array" can still be checked.
// A member that is not an array is kept in the tree as it is.
struct StreamedArray {
  std::string key;
  std::function<void(const Json& element, std::size_t index)> on_element;
};

// Parses `text`; any syntax error, excess nesting, duplicate key or overflow
// throws InputError(source, pointer, ...). `streamed` may be empty.
Json ParseDocument(std::string_view text, const std::string& source,
                   std::span<const StreamedArray> streamed);

// Reads typed fields out of a parsed tree; every failure throws
// InputError(source, pointer, message).
class JsonReader {
 public:
  explicit JsonReader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }

  [[noreturn]] void Fail(const std::string& pointer, const std::string& message) const;

  // Fails with a core IsValid() explanation "field: what", on pointer +
  // "/field"; `renames` maps C++ field names to JSON keys where they differ.
  using Renames = std::initializer_list<std::pair<std::string_view, std::string_view>>;
  [[noreturn]] void FailWithField(const std::string& pointer, const std::string& why,
                                  Renames renames = {}) const;

  // Checks that `value` is an object with keys from `known` only; `what`
  // names it in messages ("a sensor").
  void ExpectObject(const Json& value, const std::string& pointer, std::string_view what,
                    std::initializer_list<std::string_view> known) const;
  // Checks that `value` is an array of at most `max_size` elements.
  void ExpectArray(const Json& value, const std::string& pointer, std::string_view what,
                   std::size_t max_size) const;

  // The member `key` of an object, or null when absent.
  static const Json* Find(const Json& object, std::string_view key);
  // The member `key`; fails when it is absent.
  const Json& Require(const Json& object, const std::string& pointer, std::string_view key) const;

  // A number (always finite: ParseDocument rejects overflow).
  double Number(const Json& value, const std::string& pointer) const;
  // An integral number >= 0 (3 and 3.0 alike), returned exactly up to 2^53.
  double NonNegativeInteger(const Json& value, const std::string& pointer) const;
  // An integer in [0, max_count]: a count or a size.
  int Count(const Json& value, const std::string& pointer, int max_count) const;
  std::string String(const Json& value, const std::string& pointer) const;
  // A point [x, y].
  Vec2 Point(const Json& value, const std::string& pointer) const;

 private:
  std::string source_;
};

// An integral value read by NonNegativeInteger() as text: 3, not 3.0.
std::string FormatInteger(double value);

// "an object", "an array", "a string", "true", "null", ...: what a value
// is, for "must be a number, got a string".
std::string Describe(const Json& value);

}  // namespace foa::io::internal
