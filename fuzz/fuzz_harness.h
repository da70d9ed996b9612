// The rule every fuzz harness holds its parser to: for any bytes, either a
// result or a foa::InputError whose what() is one line (docs/reliability.md:
// exit status 2). Anything else — another exception, a crash, a sanitizer
// report, a message of two lines — ends the process, which libFuzzer
// reports as a finding and the regression replay (replay_main.cc) as a
// failed test.
//
//   extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
//     return foa::fuzz::Run(data, size, [](const std::string& text) {
//       foa::io::ParseInstance(text, "fuzz.json");
//     });
//   }
//
// Warnings:
//  1. A harness is built twice: with clang and -fsanitize=fuzzer by
//     scripts/fuzz.sh, and with the default compiler into a replay program
//     that the default test suite runs on fuzz/regression/ and the seeds.
//  2. `parse` receives a copy of the bytes in a std::string, so it may read
//     them as text; the bytes need not be UTF-8 or end with a newline.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "foa/input_error.h"

namespace foa::fuzz {

template <typename Parse>
int Run(const std::uint8_t* data, std::size_t size, const Parse& parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse(text);
  } catch (const InputError& error) {
    const std::string_view what = error.what();
    if (what.empty() || what.find_first_of("\n\r") != std::string_view::npos) {
      std::fprintf(stderr, "InputError of more than one line: %s\n", error.what());
      std::abort();
    }
  }
  return 0;
}

}  // namespace foa::fuzz
