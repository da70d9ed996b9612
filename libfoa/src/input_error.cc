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
    : std::runtime_error(OneLine(source, location, message)),
      source_(std::move(source)),
      location_(std::move(location)),
      message_(std::move(message)) {}

}  // namespace foa
