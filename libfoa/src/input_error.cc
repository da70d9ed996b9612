#include "foa/input_error.h"

namespace foa {
namespace {

std::string OneLine(const std::string& source, const std::string& location,
                    const std::string& message) {
  std::string line = source;
  if (!location.empty()) line += ": " + location;
  return line + ": " + message;
}

}  // namespace

InputError::InputError(std::string source, std::string location, std::string message)
    : std::runtime_error(""),
      source_(EscapeControlCharacters(source)),
      location_(EscapeControlCharacters(location)),
      message_(EscapeControlCharacters(message)) {
  std::runtime_error::operator=(std::runtime_error(OneLine(source_, location_, message_)));
}

std::string EscapeControlCharacters(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string result;
  result.reserve(text.size());
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      result += "\\n";
    } else if (c == '\t') {
      result += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      result += "\\u00";
      result += kHex[byte >> 4];
      result += kHex[byte & 0xf];
    } else {
      result += c;
    }
  }
  return result;
}

}  // namespace foa
