// A replay recorder: what a browser page needs to play a run back step by
// step — the scene, and per step and strategy the true positions, the
// estimates, a subsample of each target's particles, the chosen pairs, and
// per target its best candidate pairs with their errors or the reason it
// went untracked — kept compact while the run goes (positions quantised to
// 16 bits about the scene's box, particles to 8-bit offsets from their
// estimate), then encoded into the replay format of docs/replay.md, which
// replay_page.h wraps into one self-contained replay.html.
//
//   foa::simulation::ReplaySetup setup;
//   setup.kind = "demo";
//   setup.scene = scene;
//   setup.region = foa::simulation::Region::Box({0, 0}, {100, 100});
//   setup.strategies = {"greedy", "2-local"};
//   setup.steps = 200;
//   setup.num_targets = 10;
//   foa::simulation::ReplayRecorder recorder(setup, {.particles_per_target = 50});
//   for (int step = 1; step <= 200; ++step) recorder.AddTruth(truth_of(step));
//   // ... in each strategy's world, after its step:
//   recorder.AddStep(strategy, {.estimates = means,
//                               .particles = [&](int k) { return cloud_of(k); },
//                               .tracks = plan.tracks, .candidates = &candidates,
//                               .measured = measured, .rmse = rmse});
//   std::string bytes = recorder.Encode();
//
// Warnings:
//  1. Steps are recorded in order: AddTruth() for step 0, 1, ..., AddStep()
//     per strategy likewise. Distinct strategies may record from distinct
//     threads at once (each writes only its own columns); one strategy from
//     one thread at a time. AddTruth() and Encode() must not overlap any
//     other call.
//  2. Memory is bounded: a replay keeps only the first recorded_steps()
//     steps, as many as ReplayOptions::max_bytes holds at the most a step
//     can take (BytesPerStep()); later steps are accepted and dropped. The
//     budget must hold one step (the constructor checks it; RunDemo reports
//     a --replay-particles too large for it as bad input).
//  3. Positions are stored in the box Q of B (the whole scene's box,
//     scene_view.h) widened by B's larger side on every side: resolution 3
//     B's side / 65534 (1 cm for the default demo, 10 cm for a 2 km city).
//     Positions outside Q are clamped to its edge; non-finite ones are
//     stored as absent.
//  4. Encode() is a programming error (FOA_CHECK) before every strategy and
//     the truth hold recorded_steps() steps.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "foa/candidate_set.h"
#include "foa/candidate_track.h"
#include "foa/geometry.h"
#include "foa/scene.h"
#include "foa/simulation/region.h"

namespace foa::simulation {

// The replay format's version (docs/replay.md): raised whenever a reader of
// the previous version would misread the new one.
inline constexpr int kReplaySchemaVersion = 1;

// Why a target has, or lacks, a pair at a step (docs/replay.md, "status").
enum class ReplayStatus : std::uint8_t {
  kTracked = 0,       // assigned, and a measurement of its pair reached its estimate
  kNoCandidate = 1,   // no pair of sensors that both see it rates it within delta_0
  kSensorsTaken = 2,  // it has candidates, and each shares a sensor with an assigned pair
  kNotChosen = 3,     // a candidate with both sensors free was left out by the assigner
  kNotMeasured = 4,   // assigned, but no measurement of the pair was used (a camera that
                      // does not truly see it; an experiment's fallback)
  kUnassigned = 5,    // no pair, and no candidates were recorded to say why
};

struct ReplayOptions {
  // Particles kept per target and step: every k-th, k = ceil(n / this), as
  // the scene picture subsamples (ParticleStride, scene_view.h); 0 keeps
  // none. In [0, 100000].
  int particles_per_target = 50;
  // Candidate pairs kept per target and step, lowest error first; every
  // candidate is counted. In [0, 255].
  int candidates_per_target = 8;
  // The most bytes the recording may take (the encoded data is no larger;
  // replay.html about 4/3 of it): 32 MiB, 20 steps of scenarios/city.yaml
  // with room to spare. At least one step's worth (BytesPerStep()).
  long long max_bytes = 32LL << 20;

  // The ranges above; why in *why, naming the field.
  bool IsValid(std::string* why) const;
};

// What a replay shares over its steps.
struct ReplaySetup {
  // What the page plots under the scene: "demo" the valid tracks per step,
  // "line" and "circle" the per-step squared error.
  std::string kind = "demo";
  std::string title;  // the page's heading
  Scene scene;
  Region region;  // where the targets move; with the sensors, the box B
  std::vector<std::string> strategies;
  int steps = 0;        // steps of the run, >= 1
  int first_step = 1;   // the number of the first step (the demo 1, the experiments 0)
  int num_targets = 0;  // >= 0
  // Whether every step carries its candidate set (ReplayStep::candidates):
  // the demo's do; the experiments keep none.
  bool candidates = true;
  std::string metric;  // the error metric's name, for the page
  // delta_0 in the metric's unit; +inf: every finite error is a candidate.
  double threshold = std::numeric_limits<double>::infinity();
  std::uint64_t seed = 0;
};

// One strategy's step. Spans are read during AddStep() only.
struct ReplayStep {
  std::span<const Vec2> estimates = {};  // one per target, m
  // The particles of target k (2 x n, m, after the step's update), asked
  // for once per target, in order, so that a run need not hold every
  // target's copy at once; may be empty when options.particles_per_target
  // is 0.
  std::function<Eigen::Matrix2Xd(int target)> particles = {};
  // The assignment; an error that the run does not know is NaN.
  std::span<const CandidateTrack> tracks = {};
  // The step's valid tracks when setup.candidates, else null (an
  // unassigned target is then kUnassigned).
  const CandidateSet* candidates = nullptr;
  // One per target, or empty (all): nonzero when a measurement of its pair
  // reached its estimate.
  std::span<const std::uint8_t> measured = {};
  // sqrt(mean over targets |estimate - truth|^2), m.
  double rmse = 0.0;
};

class ReplayRecorder {
 public:
  // setup.steps >= 1, setup.num_targets >= 0, at least one strategy, and
  // valid options (FOA_CHECK: the callers check their input first).
  ReplayRecorder(ReplaySetup setup, ReplayOptions options = {});
  ReplayRecorder(ReplayRecorder&&) noexcept;
  ReplayRecorder& operator=(ReplayRecorder&&) noexcept;
  ~ReplayRecorder();

  // The most bytes one step of every strategy takes, truth included, for
  // these counts and options.
  static long long BytesPerStep(int num_sensors, int num_targets, int num_strategies,
                                const ReplayOptions& options);

  // The steps kept (warning 2): min(steps, max_bytes / BytesPerStep()).
  int recorded_steps() const { return recorded_steps_; }
  const ReplaySetup& setup() const { return setup_; }

  // The true positions of the next step, one per target.
  void AddTruth(std::span<const Vec2> positions);
  // The next step of strategy `strategy` (an index into setup.strategies).
  void AddStep(int strategy, const ReplayStep& step);

  // The replay's bytes: docs/replay.md's container, its JSON header and its
  // sections.
  std::string Encode() const;

 private:
  struct Columns;  // the recorded columns (replay_recorder.cc)

  ReplaySetup setup_;
  ReplayOptions options_;
  int recorded_steps_ = 0;
  std::unique_ptr<Columns> columns_;
};

}  // namespace foa::simulation
