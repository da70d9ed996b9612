// Fuzzes the assignment JSON that `foa solve --initial` reads back as a
// warm start (docs/formats.md), against the candidates of
// tests/data/explicit_small.json, then has 2-local improve what it read:
// whatever the file, the warm start reaching the assigner is a packing.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "foa/io/assignment_json.h"
#include "foa/plugins/builtins.h"
#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // 4 sensors, 3 targets: tests/data/explicit_small.json.
  static const foa::CandidateSet candidates(
      4, 3, {{0, 1, 0, 1.0}, {2, 3, 1, 1.5}, {1, 2, 2, 0.25}, {0, 3, 2, 0.75}, {1, 3, 0, 2.0}});
  return foa::fuzz::Run(data, size, [](const std::string& text) {
    const std::vector<int> initial = foa::io::ParseAssignment(text, "fuzz.json", candidates);
    foa::plugins::Builtins().assigners.Create("2-local")->Solve(
        {.candidates = candidates, .initial = initial});
  });
}
