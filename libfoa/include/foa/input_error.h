// InputError: the second error channel (STYLE.md §5) — bad input at the
// boundary (files, options, registry names).
//
// It carries *where* (the file or "command line", and a JSON pointer such as
// "/tracks/3/0" or an option such as "--threshold") and *what*. what() is
// the one line an application prints before exiting with status 2:
//
//   instance.json: /tracks/3/0: sensor index 7 out of range [0, 5)
#pragma once

#include <stdexcept>
#include <string>

namespace foa {

class InputError : public std::runtime_error {
 public:
  // `source`: file name, or "command line"; `location`: JSON pointer, option
  // name or empty; `message`: what is wrong, without a trailing period.
  InputError(std::string source, std::string location, std::string message);

  const std::string& source() const { return source_; }
  const std::string& location() const { return location_; }
  const std::string& message() const { return message_; }

 private:
  std::string source_;
  std::string location_;
  std::string message_;
};

}  // namespace foa
