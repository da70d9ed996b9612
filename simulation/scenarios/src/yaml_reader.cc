#include "internal/yaml_reader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "foa/input_error.h"

namespace foa::simulation::internal {
namespace {

int LineOf(const YAML::Node& node, int fallback) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : fallback;
}

// A key or value quoted in a message, with control characters (a newline in
// a quoted key) shown as '?', so the error stays one line.
std::string Printable(std::string text) {
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return text;
}

// Stops a yaml-cpp parse at the first alias (warning 6), reading the text
// as events, without building its tree. It also stops one that makes no
// progress: on a document that starts with a flow indicator (",") yaml-cpp
// 0.7 starts the same empty document again and again, for ever.
class AliasFinder : public YAML::EventHandler {
 public:
  struct Found {
    int line;
  };
  struct Stuck {
    int line;
  };
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { throw Found{mark.line + 1}; }
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (documents_++ > 0 && mark.pos <= last_start_) throw Stuck{mark.line + 1};
    last_start_ = mark.pos;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  int documents_ = 0;
  int last_start_ = 0;  // where the last document started, in characters
};

}  // namespace

std::string FormatNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// (Appended piece by piece: GCC 12 warns falsely, -Wrestrict, on
// "literal" + std::string&&.)
std::string FormatPoint(const Vec2& point) {
  std::string text = "[";
  text += FormatNumber(point.x());
  text += ", ";
  text += FormatNumber(point.y());
  text += "]";
  return text;
}

YamlReader::YamlReader(YAML::Node node, std::string source, std::string path, int line)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)), line_(line) {}

YamlReader YamlReader::Parse(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    std::istringstream events(text);
    YAML::Parser parser(events);
    AliasFinder aliases;
    while (parser.HandleNextDocument(aliases)) {
    }
    root = YAML::Load(text);
  } catch (const AliasFinder::Stuck& stuck) {
    throw InputError(source + ":" + std::to_string(stuck.line), "",
                     "not valid YAML: the parser gets no further here");
  } catch (const AliasFinder::Found& alias) {
    throw InputError(source + ":" + std::to_string(alias.line), "",
                     "aliases (*name) are not allowed in a scenario: write the value out");
  } catch (const YAML::DeepRecursion& error) {
    // yaml-cpp refuses nesting past its limit with the message "bad file".
    throw InputError(
        source + ":" + std::to_string(error.mark.line + 1), "",
        "nested " + std::to_string(error.depth()) + " levels deep: no scenario field needs that");
  } catch (const YAML::Exception& error) {
    throw InputError(source + ":" + std::to_string(error.mark.line + 1), "",
                     "not valid YAML: " + error.msg);
  }
  if (!root.IsDefined() || root.IsNull()) throw InputError(source, "", "empty scenario");
  YamlReader reader(root, source, "", LineOf(root, 1));
  if (!root.IsMap()) reader.Fail("must be a map of fields");
  return reader;
}

int YamlReader::line() const { return line_; }

void YamlReader::Fail(const std::string& message) const {
  throw InputError(source_ + ":" + std::to_string(line_), path_, message);
}

bool YamlReader::Has(std::string_view key) const { return Find(key).has_value(); }

std::optional<YamlReader> YamlReader::Find(std::string_view key) const {
  if (!node_.IsMap()) Fail("must be a map of fields");
  const YAML::Node child = node_[std::string(key)];
  if (!child.IsDefined() || child.IsNull()) return std::nullopt;
  return YamlReader(child, source_, path_ + "/" + std::string(key), LineOf(child, line_));
}

YamlReader YamlReader::Child(std::string_view key) const {
  std::optional<YamlReader> child = Find(key);
  if (!child) Fail("missing field '" + std::string(key) + "'");
  return *child;
}

std::vector<YamlReader> YamlReader::Elements() const {
  if (!node_.IsSequence()) Fail("must be a list");
  std::vector<YamlReader> elements;
  elements.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node element = node_[i];
    elements.push_back(
        YamlReader(element, source_, path_ + "/" + std::to_string(i), LineOf(element, line_)));
  }
  return elements;
}

std::vector<YamlReader::Entry> YamlReader::Entries() const {
  if (!node_.IsMap()) Fail("must be a map of fields");
  std::vector<Entry> entries;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    const YamlReader at_key(entry.first, source_, path_ + "/" + Printable(key),
                            LineOf(entry.first, line_));
    // yaml-cpp keeps the first of two equal keys; a repeat is a mistake.
    for (const Entry& earlier : entries) {
      if (earlier.key == key) at_key.Fail("field '" + Printable(key) + "' is given twice");
    }
    const YamlReader value(entry.second, source_, at_key.path_, LineOf(entry.second, at_key.line_));
    entries.push_back({key, at_key, value});
  }
  return entries;
}

void YamlReader::RejectUnknownKeys(std::initializer_list<std::string_view> known) const {
  for (const Entry& entry : Entries()) {
    bool found = false;
    for (std::string_view name : known) found = found || name == entry.key;
    if (found) continue;
    std::string names;
    for (std::string_view name : known) names += (names.empty() ? "" : ", ") + std::string(name);
    entry.at_key.Fail("unknown field '" + Printable(entry.key) + "' (known: " + names + ")");
  }
}

double YamlReader::Number() const {
  if (!node_.IsScalar()) Fail("must be a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node_, value)) {
    Fail("must be a number, got '" + Printable(node_.Scalar()) + "'");
  }
  if (std::isnan(value)) Fail("must be a number, got NaN");
  return value;
}

double YamlReader::Number(double min, double max) const {
  const double value = Number();
  if (!(value >= min && value <= max)) {
    Fail("must be in [" + FormatNumber(min) + ", " + FormatNumber(max) + "], got " +
         FormatNumber(value));
  }
  return value;
}

double YamlReader::NumberAtMost(double max) const {
  const double value = Number();
  if (value > max) Fail("must be at most " + FormatNumber(max) + ", got " + FormatNumber(value));
  return value;
}

double YamlReader::Positive() const {
  const double value = NumberAtMost(kMaxLength);
  if (!(value > 0)) Fail("must be a finite number > 0, got " + FormatNumber(value));
  return value;
}

long long YamlReader::Integer(long long min, long long max) const {
  if (!node_.IsScalar()) Fail("must be an integer");
  // Plain decimal digits with an optional '-': yaml-cpp alone would read
  // "010" as octal 8 and accept "0x10" and "+5".
  const std::string& text = node_.Scalar();
  const std::size_t digits = !text.empty() && text[0] == '-' ? 1 : 0;
  bool decimal = text.size() > digits && text.size() - digits <= 18;
  for (std::size_t i = digits; i < text.size(); ++i)
    decimal = decimal && std::isdigit(static_cast<unsigned char>(text[i]));
  if (!decimal) Fail("must be an integer (decimal digits), got '" + Printable(text) + "'");
  const long long value = std::stoll(text);
  if (value < min || value > max) {
    Fail("must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
         std::to_string(value));
  }
  return value;
}

std::uint64_t YamlReader::Seed() const {
  const std::string text = node_.IsScalar() ? node_.Scalar() : std::string();
  std::uint64_t seed = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || error != std::errc() ||
      end != text.data() + text.size()) {
    Fail("must be an integer in [0, 18446744073709551615], got '" + Printable(text) + "'");
  }
  return seed;
}

std::string YamlReader::String() const {
  if (!node_.IsScalar()) Fail("must be a string");
  return node_.Scalar();
}

Vec2 YamlReader::Point() const {
  if (!node_.IsSequence() || node_.size() != 2) Fail("must be a point [x, y]");
  const std::vector<YamlReader> xy = Elements();
  const Vec2 point(xy[0].Number(), xy[1].Number());
  if (!(point.cwiseAbs().array() <= kMaxLength).all()) {
    Fail("must be a point of finite coordinates in [" + FormatNumber(-kMaxLength) + ", " +
         FormatNumber(kMaxLength) + "], got " + FormatPoint(point));
  }
  return point;
}

std::string YamlReader::Choice(std::initializer_list<std::string_view> choices) const {
  const std::string value = String();
  std::string names;
  for (std::string_view choice : choices) {
    if (choice == value) return value;
    names += (names.empty() ? "" : ", ") + std::string(choice);
  }
  Fail("must be one of " + names + ", got '" + Printable(value) + "'");
}

}  // namespace foa::simulation::internal
