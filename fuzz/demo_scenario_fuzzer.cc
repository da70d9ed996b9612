// Fuzzes the demo scenario YAML of `foa demo --scenario` (docs/scenarios.md):
// ParseDemoScenario, which reads, checks and lays out the whole scenario —
// regions, scattered cameras and targets, occluders — without simulating.
#include <cstddef>
#include <cstdint>
#include <string>

#include "foa/simulation/demo_scenario.h"
#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return foa::fuzz::Run(data, size, [](const std::string& text) {
    foa::simulation::ParseDemoScenario(text, "fuzz.yaml");
  });
}
