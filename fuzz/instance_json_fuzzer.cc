// Fuzzes the instance JSON of `foa solve`, both forms (docs/formats.md):
// ParseInstance, then, for an instance small enough to be cheap, what solve
// does with it — the candidates (a scene's valid tracks under its metric),
// 2-local's answer and its JSON — so odd geometry and extreme numbers reach
// the builder, the metrics and the assigner too.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>

#include "foa/io/assignment_json.h"
#include "foa/io/instance_json.h"
#include "foa/plugins/builtins.h"
#include "foa/valid_track_builder.h"
#include "fuzz_harness.h"

namespace {

// Past these the solve is left out: it would only slow the search down.
constexpr int kMaxSolvedSensors = 64;
constexpr int kMaxSolvedTargets = 64;

void SolveSmall(foa::io::Instance& instance) {
  const foa::plugins::BuiltinRegistries& builtins = foa::plugins::Builtins();
  foa::CandidateSet candidates;
  if (auto* explicit_form = std::get_if<foa::io::ExplicitInstance>(&instance.form)) {
    if (explicit_form->num_sensors > kMaxSolvedSensors ||
        explicit_form->num_targets > kMaxSolvedTargets) {
      return;
    }
    candidates = foa::CandidateSet(explicit_form->num_sensors, explicit_form->num_targets,
                                   std::move(explicit_form->tracks));
  } else {
    const auto& scene = std::get<foa::io::SceneInstance>(instance.form);
    if (scene.scene.num_sensors() > kMaxSolvedSensors ||
        static_cast<int>(scene.beliefs.size()) > kMaxSolvedTargets) {
      return;
    }
    const std::unique_ptr<foa::ErrorMetric> metric = builtins.metrics.Create(
        scene.metric.value_or(foa::io::kDefaultMetric), instance.source, "/metric");
    foa::ValidTrackBuilder::Options options;
    options.threshold = scene.threshold;
    candidates = foa::ValidTrackBuilder(options).Build(scene.scene, scene.beliefs, *metric);
  }
  const foa::AssignmentResult result =
      builtins.assigners.Create("2-local")->Solve({.candidates = candidates});
  foa::io::FormatAssignment(result, candidates, "2-local", foa::Objective::kMaxTracks);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return foa::fuzz::Run(data, size, [](const std::string& text) {
    foa::io::Instance instance = foa::io::ParseInstance(text, "fuzz.json");
    SolveSmall(instance);
  });
}
