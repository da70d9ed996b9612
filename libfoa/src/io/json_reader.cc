#include "json_reader.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "foa/input_error.h"

namespace foa::io::internal {
namespace {

// nlohmann's SAX events turned into a tree, with the pointer of the value
// being read always at hand (see json_reader.h).
class TreeBuilder {
 public:
  TreeBuilder(std::string_view text, const std::string& source,
              std::span<const StreamedArray> streamed)
      : text_size_(text.size()), source_(source), streamed_(streamed) {}

  bool null() { return Complete(Json(nullptr)); }
  bool boolean(bool value) { return Complete(Json(value)); }
  bool number_integer(Json::number_integer_t value) { return Complete(Json(value)); }
  bool number_unsigned(Json::number_unsigned_t value) { return Complete(Json(value)); }
  // nlohmann reports a literal beyond a double (1e999) through parse_error.
  bool number_float(Json::number_float_t value, const Json::string_t& /*literal*/) {
    return Complete(Json(value));
  }
  bool string(Json::string_t& value) { return Complete(Json(std::move(value))); }
  bool binary(Json::binary_t& value) { return Complete(Json(std::move(value))); }
  bool start_object(std::size_t /*size*/) { return Open(Json::object()); }
  bool start_array(std::size_t /*size*/) { return Open(Json::array()); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }

  bool key(Json::string_t& key) {
    Frame& top = stack_.back();
    if (top.container->contains(key)) {
      Fail(ChildPointer(PointerOf(stack_.size() - 1), key), "duplicate key");
    }
    top.key = std::move(key);
    top.has_child = true;
    return true;
  }

  // `position` counts the characters read: up to and including the
  // offending one for a syntax error, up to the end of the number for an
  // overflow.
  bool parse_error(std::size_t position, const std::string& last_token,
                   const Json::exception& error) {
    // what() reads "[json.exception.parse_error.101] parse error at line 1,
    // column 5: syntax error while parsing ..." or "[json.exception.
    // out_of_range.406] number overflow parsing '1e999'".
    std::string detail = error.what();
    detail = detail.substr(detail.find("] ") + 2);
    const std::string_view kSyntax = "parse error at ";
    if (detail.rfind(kSyntax, 0) != 0) {
      const std::size_t start = position - std::min(position, last_token.size());
      Fail(PointerOf(stack_.size()),
           detail + " at byte " + std::to_string(start) + ": beyond the range of a double");
    }
    const std::size_t offset = position > 0 ? position - 1 : 0;
    const bool truncated = offset >= text_size_;
    Fail(PointerOf(stack_.size()), std::string(truncated ? "truncated" : "not valid") +
                                       " JSON at byte " + std::to_string(offset) + ", " +
                                       detail.substr(kSyntax.size()));
  }

  Json TakeRoot() { return std::move(root_); }

 private:
  struct Frame {
    Json* container = nullptr;                // null for a streamed array
    const StreamedArray* streamed = nullptr;  // the streamed array
    std::string key;                          // objects: the member being read
    std::size_t index = 0;                    // arrays: the element being read
    bool has_child = false;                   // objects: a key has been read
  };

  [[noreturn]] void Fail(const std::string& pointer, const std::string& message) const {
    throw InputError(source_, pointer, message);
  }

  // The pointer through the first `depth` frames.
  std::string PointerOf(std::size_t depth) const {
    std::string pointer;
    for (std::size_t i = 0; i < depth; ++i) {
      const Frame& frame = stack_[i];
      if (frame.container == nullptr || frame.container->is_array()) {
        pointer = ChildPointer(pointer, frame.index);
      } else if (frame.has_child) {
        pointer = ChildPointer(pointer, frame.key);
      }
    }
    return pointer;
  }

  // The streamed array whose member of the top-level object opens now, or
  // null.
  const StreamedArray* StreamedMember() const {
    if (stack_.size() != 1 || !stack_[0].container->is_object()) return nullptr;
    for (const StreamedArray& member : streamed_) {
      if (stack_[0].key == member.key) return &member;
    }
    return nullptr;
  }

  // Places a new value in its parent and returns where it lives.
  Json* Insert(Json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& top = stack_.back();
    if (top.container == nullptr) {
      element_ = std::move(value);
      return &element_;
    }
    if (top.container->is_array()) {
      top.container->push_back(std::move(value));
      return &top.container->back();
    }
    return &top.container->emplace(top.key, std::move(value)).first.value();
  }

  // A value is complete in its parent: move past it, so that the pointer
  // names the next element of an array, or the object itself until the
  // next key.
  void Finished() {
    if (stack_.empty()) return;
    Frame& top = stack_.back();
    if (top.streamed != nullptr) {
      top.streamed->on_element(element_, top.index);
      element_ = Json();
    }
    ++top.index;
    top.has_child = false;
  }

  bool Complete(Json value) {
    Insert(std::move(value));
    Finished();
    return true;
  }

  bool Open(Json container) {
    if (stack_.size() >= static_cast<std::size_t>(kMaxNesting)) {
      Fail(PointerOf(stack_.size()),
           "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
    }
    if (const StreamedArray* member = container.is_array() ? StreamedMember() : nullptr) {
      Insert(Json::array());  // the placeholder: the member exists and is an array
      Frame frame;
      frame.streamed = member;
      stack_.push_back(std::move(frame));
      return true;
    }
    Frame frame;
    frame.container = Insert(std::move(container));
    stack_.push_back(std::move(frame));
    return true;
  }

  bool Close() {
    stack_.pop_back();
    Finished();
    return true;
  }

  std::size_t text_size_;
  const std::string& source_;
  std::span<const StreamedArray> streamed_;
  Json root_;
  Json element_;  // the streamed element being built
  std::vector<Frame> stack_;
};

std::string JoinNames(std::initializer_list<std::string_view> names) {
  std::string joined;
  for (std::string_view name : names) {
    if (!joined.empty()) joined += ", ";
    joined += name;
  }
  return joined;
}

}  // namespace

std::string Printable(std::string_view text, std::size_t max_length) {
  std::string result = EscapeControlCharacters(text.substr(0, max_length));
  if (text.size() > max_length) result += "...";
  return result;
}

std::string ChildPointer(std::string_view parent, std::string_view key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') {
      escaped += "~0";
    } else if (c == '/') {
      escaped += "~1";
    } else {
      escaped += c;
    }
  }
  return std::string(parent) + "/" + Printable(escaped);
}

std::string ChildPointer(std::string_view parent, std::size_t index) {
  return std::string(parent) + "/" + std::to_string(index);
}

Json ParseDocument(std::string_view text, const std::string& source,
                   std::span<const StreamedArray> streamed) {
  // nlohmann's lexer reads a NUL byte as the end of the input and would
  // ignore whatever follows; JSON text never contains one.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    throw InputError(source, "",
                     "not valid JSON at byte " + std::to_string(nul) + ": a NUL character");
  }
  TreeBuilder builder(text, source, streamed);
  // Strict: anything after the value is an error. TreeBuilder throws on
  // every failure, so a false return cannot reach here unnoticed.
  Json::sax_parse(text.begin(), text.end(), &builder, nlohmann::json::input_format_t::json,
                  /*strict=*/true);
  return builder.TakeRoot();
}

std::string FormatInteger(double value) {
  return value < 1e18 ? std::to_string(static_cast<long long>(value)) : Json(value).dump();
}

std::string Describe(const Json& value) {
  switch (value.type()) {
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case Json::value_t::null:
      return "null";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

void JsonReader::Fail(const std::string& pointer, const std::string& message) const {
  throw InputError(source_, pointer, message);
}

void JsonReader::FailWithField(const std::string& pointer, const std::string& why,
                               Renames renames) const {
  const std::size_t colon = why.find(": ");
  if (colon == std::string::npos) Fail(pointer, why);
  std::string_view field = std::string_view(why).substr(0, colon);
  for (const auto& [cpp_name, json_name] : renames) {
    if (field == cpp_name) field = json_name;
  }
  Fail(ChildPointer(pointer, field), why.substr(colon + 2));
}

void JsonReader::ExpectObject(const Json& value, const std::string& pointer, std::string_view what,
                              std::initializer_list<std::string_view> known) const {
  if (!value.is_object()) {
    Fail(pointer, "must be an object (" + std::string(what) + "), got " + Describe(value));
  }
  for (const auto& [key, unused] : value.items()) {
    bool listed = false;
    for (std::string_view name : known) listed = listed || key == name;
    if (!listed) {
      Fail(ChildPointer(pointer, key),
           "unknown field in " + std::string(what) + " (known: " + JoinNames(known) + ")");
    }
  }
}

void JsonReader::ExpectArray(const Json& value, const std::string& pointer, std::string_view what,
                             std::size_t max_size) const {
  if (!value.is_array()) {
    Fail(pointer, "must be an array (" + std::string(what) + "), got " + Describe(value));
  }
  if (value.size() > max_size) {
    Fail(pointer, "has " + std::to_string(value.size()) + " elements, more than the limit of " +
                      std::to_string(max_size));
  }
}

const Json* JsonReader::Find(const Json& object, std::string_view key) {
  const auto member = object.find(key);
  return member == object.end() ? nullptr : &*member;
}

const Json& JsonReader::Require(const Json& object, const std::string& pointer,
                                std::string_view key) const {
  const Json* member = Find(object, key);
  if (member == nullptr) Fail(ChildPointer(pointer, key), "required field is missing");
  return *member;
}

double JsonReader::Number(const Json& value, const std::string& pointer) const {
  if (!value.is_number()) Fail(pointer, "must be a number, got " + Describe(value));
  return value.get<double>();
}

double JsonReader::NonNegativeInteger(const Json& value, const std::string& pointer) const {
  const double number = Number(value, pointer);
  if (std::floor(number) != number) {
    Fail(pointer, "must be an integer, got the fraction " + value.dump());
  }
  if (number < 0) Fail(pointer, "must be a non-negative integer, got " + value.dump());
  return number;
}

int JsonReader::Count(const Json& value, const std::string& pointer, int max_count) const {
  const double count = NonNegativeInteger(value, pointer);
  if (count > max_count) {
    Fail(pointer, value.dump() + " exceeds the limit of " + std::to_string(max_count));
  }
  return static_cast<int>(count);
}

std::string JsonReader::String(const Json& value, const std::string& pointer) const {
  if (!value.is_string()) Fail(pointer, "must be a string, got " + Describe(value));
  return value.get<std::string>();
}

Vec2 JsonReader::Point(const Json& value, const std::string& pointer) const {
  if (!value.is_array()) Fail(pointer, "must be a point [x, y], got " + Describe(value));
  if (value.size() != 2) {
    Fail(pointer,
         "must be a point [x, y], got an array of " + std::to_string(value.size()) + " elements");
  }
  return {Number(value[0], ChildPointer(pointer, std::size_t{0})),
          Number(value[1], ChildPointer(pointer, std::size_t{1}))};
}

}  // namespace foa::io::internal
