// The core alone: a metric of the program's own rates the pairs of three
// cameras, the valid-track builder keeps those under delta_0, and an
// explicit instance read through foa::io gives the same candidates.
#include <cstdio>

#include "foa/candidate_set.h"
#include "foa/error_metric.h"
#include "foa/io/instance_json.h"
#include "foa/scene.h"
#include "foa/target_belief.h"
#include "foa/testing/brute_force.h"
#include "foa/valid_track_builder.h"

namespace {

// The product of the two distances to the target: small for near pairs.
class DistanceProduct final : public foa::PairErrorMetric {
 public:
  double PairError(const foa::Sensor& a, const foa::Sensor& b,
                   const foa::TargetBelief& belief) const override {
    return (a.position - belief.mean).norm() * (b.position - belief.mean).norm();
  }
};

}  // namespace

int main() {
  foa::Scene scene;
  for (double x : {0.0, 1.0, 3.0}) scene.sensors.push_back(foa::Sensor::Bearing({x, 0.0}));
  const std::vector<foa::TargetBelief> beliefs = {{.mean = {0.0, 1.0}}};
  // Pair errors: (0, 1) sqrt 2, (0, 2) sqrt 10, (1, 2) sqrt 20; delta_0 = 4
  // drops (1, 2).
  foa::ValidTrackBuilder::Options options;
  options.threshold = 4.0;
  const foa::CandidateSet candidates =
      foa::ValidTrackBuilder(options).Build(scene, beliefs, DistanceProduct());
  const foa::testing::BruteForceOptimum best = foa::testing::SolveByBruteForce(candidates);
  const foa::io::Instance instance = foa::io::ParseInstance(
      R"({"num_sensors": 3, "num_targets": 1, "tracks": [[0, 1, 0, 1.4142], [0, 2, 0, 3.1623]]})",
      "inline");
  const auto& tracks = std::get<foa::io::ExplicitInstance>(instance.form).tracks;
  std::printf("%d candidates, best error %.4f; the file lists %zu\n", candidates.size(),
              best.total_error, tracks.size());
  return candidates.size() == 2 && tracks.size() == 2 && best.num_tracks == 1 ? 0 : 1;
}
