// Fuzzes the scenario YAMLs of `foa experiment line` and `foa experiment
// circle` (docs/experiments.md): each input goes to both parsers, since
// their files share most keys and a mutation of one is often a file of the
// other.
#include <cstddef>
#include <cstdint>
#include <string>

#include "foa/simulation/experiment_scenario.h"
#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  foa::fuzz::Run(data, size, [](const std::string& text) {
    foa::simulation::ParseLineScenario(text, "fuzz.yaml");
  });
  return foa::fuzz::Run(data, size, [](const std::string& text) {
    foa::simulation::ParseCircleScenario(text, "fuzz.yaml");
  });
}
