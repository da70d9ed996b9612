// CsvField: one field of the CSV files runs write (steps.csv, cells.csv),
// as RFC 4180 has it: quoted when it holds a comma, a quote or a line
// break, its quotes doubled.
//
//   foa::simulation::CsvField("must be >= 0, got -1");  // "\"must be >= 0, got -1\""
#pragma once

#include <string>

namespace foa::simulation {

inline std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace foa::simulation
