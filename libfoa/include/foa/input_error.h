// InputError: the second error channel (STYLE.md §5) — bad input at the
// boundary (files, options, registry names).
//
// It carries *where* (the file or "command line", and a JSON pointer such as
// "/tracks/3/0" or an option such as "--threshold") and *what*. what() is
// the one line an application prints before exiting with status 2:
//
//   instance.json: /tracks/3/0: sensor index 7 out of range [0, 5)
//
// Warnings:
//  1. Always one line: control characters in the source, the location or
//     the message (a newline in a parser's message, a tab in a file name)
//     are escaped when the error is made, in what() and in the accessors.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace foa {

class InputError : public std::runtime_error {
 public:
  // `source`: file name, or "command line"; `location`: JSON pointer, option
  // name or empty; `message`: what is wrong, without a trailing period. Each
  // is kept as EscapeControlCharacters() of it.
  InputError(std::string source, std::string location, std::string message);

  const std::string& source() const { return source_; }
  const std::string& location() const { return location_; }
  const std::string& message() const { return message_; }

 private:
  std::string source_;
  std::string location_;
  std::string message_;
};

// `text` with every control character escaped, so that it prints as one
// line: a newline as \n, a tab as \t, the others (and DEL) as \u00XX. Other
// bytes, UTF-8 or not, are kept. Escaping twice changes nothing more.
std::string EscapeControlCharacters(std::string_view text);

}  // namespace foa
