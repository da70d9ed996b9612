// The plane-scattered camera demo (paper 3.5.1, `foa demo`): cameras
// scattered on a plane track targets that move at random. Each target has a
// particle filter; each step the particle-set error metric rates every pair
// of cameras that sees a target's estimate, the pairs within delta_0 are
// the candidate tracks (occluders prune what a camera cannot see), an
// assigner packs disjoint tracks (kMaxTracks), every assigned camera
// measures its target, and the filters update.
//
// Every strategy of the scenario (greedy and 2-local by default) runs its
// own world: its own filters, so its own beliefs, candidates and
// assignments. What the worlds share is chance (common random numbers):
// the true trajectories are drawn once (GenerateTrajectories), every filter
// of target k starts from the same seed in every world, and the bearing
// noise of camera c on target k at step t is CommonRandomNumbers::Normal(t,
// c, k) whoever assigned c (a range sensor's distance noise likewise). So
// the comparison of the worlds is paired, and a strategy that chose exactly
// the same tracks as another at every step would report bit-identical
// figures.
//
// One step t = 1 .. steps of one world (step 0 is the prior; the first
// assignment is made on the priors propagated one step):
//   1. the world's FilterBank predicts every filter dt forward and reports
//      the beliefs;
//   2. AttentionPlanner::Plan: ValidTrackBuilder's candidates, under
//      delta_0, from the beliefs;
//   3. greedy on the candidates; a strategy other than greedy then solves
//      with greedy's tracks as its warm start (problem.initial), so 2-local
//      starts from greedy as in the paper's Table 4, and `greedy_tracks` is
//      greedy's count on the same candidates, for free;
//   4. each assigned sensor that sees its target's TRUE position measures
//      it: a camera its bearing, atan2 of the truth + sigma * noise; a range
//      sensor its distance, |truth - sensor| + sigma * noise (a sensor whose
//      view is blocked in truth measures nothing);
//   5. the bank updates every filter with its measurements (none for an
//      unassigned target: it keeps predicting, its covariance grows); the
//      RMSE reads the filters' means.
// The README's "link foa into your tracker" walkthrough is this loop.
//
//   foa::simulation::DemoScenario scenario = foa::simulation::DefaultDemoScenario();
//   foa::simulation::DemoOptions options;
//   options.steps = 50;                         // instead of the scenario's
//   options.num_threads = 2;                    // the two worlds side by side
//   foa::simulation::DemoResult result = foa::simulation::RunDemo(scenario, options);
//   std::cout << foa::simulation::DemoTable(result);
//   foa::simulation::DemoOutputs(result).Write("foa-demo-out");
//
// Warnings:
//  1. Bad input — an unknown metric or strategy name, a strategy that cannot
//     maximise the number of tracks, a strategy whose precondition the scene
//     fails, bad options, a run too large for memory (kMaxDemoBytes) —
//     throws foa::InputError naming the field ("<file>:<line>: /strategies/1:
//     ..." when the scenario was read from a file, "command line: --metric:
//     ..."); nothing is allocated for the run, nothing is returned, so
//     nothing is written.
//  2. Results do not depend on num_threads: the worlds are independent, and
//     the filter bank and the candidate builder are deterministic for any
//     thread count. Only the seconds differ from run to run.
//  3. "2-local never has fewer tracks than greedy" holds on the same
//     candidates (valid_tracks >= greedy_tracks at every step), not across
//     worlds: a world's beliefs, and so its candidates, follow from its own
//     past assignments. ImprovementPercent() compares the worlds,
//     PairedImprovementPercent() the same candidates.
//  4. A NaN anywhere in the results is a broken invariant (FOA_CHECK): a
//     target nobody measures has a growing, finite covariance, and its error
//     stays finite.
//  5. Units: positions and errors of the estimates in metres, times in
//     seconds, the threshold in the metric's unit (particle-expected: the
//     determinant of a position covariance, m^4).
//  6. DemoOptions::seed replaces the seed of the truth, the noise and the
//     filters; cameras and target starts scattered by the scenario file keep
//     the file's seed (they were drawn when it was parsed).
//  7. Pictures are drawn by DemoOutputs(), not by RunDemo(), so a benchmark
//     of RunDemo() times the tracking alone (without options.replay, which
//     builds every step's candidates twice).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/registry.h"
#include "foa/scene.h"
#include "foa/simulation/demo_scenario.h"
#include "foa/simulation/output_folder.h"
#include "foa/simulation/progress.h"
#include "foa/simulation/region.h"
#include "foa/simulation/replay_recorder.h"
#include "foa/simulation/scene_snapshot.h"
#include "foa/target_belief.h"

namespace foa::simulation {

// The most memory a run may need, 8 GiB: RunDemo estimates, before
// allocating, the truth ((steps + 1) x targets positions), the step records
// and every world's particles (about 84 bytes a particle for a random walk,
// 116 for constant velocity), and refuses a larger run with an InputError
// naming the part that dominates ("/steps", "--steps" or
// "/filter/particles"), rather than ending in std::bad_alloc. The allowed
// ranges (10^8 steps, 10^7 particles a target, 10^6 scattered targets) would
// otherwise reach terabytes. The candidate sets, which depend on the
// beliefs, are not estimated.
inline constexpr long long kMaxDemoBytes = 8LL << 30;

struct DemoOptions {
  // Override the scenario's steps (>= 1), seed and metric name.
  std::optional<int> steps;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> metric;
  // Where names are looked up; null: the built-in metrics and assigners
  // (foa::plugins::Builtins()). Registries must outlive the call.
  const MetricRegistry* metrics = nullptr;
  const AssignerRegistry* assigners = nullptr;
  // Threads, >= 1: min(num_threads, strategies) worlds run side by side,
  // and each steps its filters (a FilterBank) and builds its candidates
  // with num_threads / that many threads, rounded down (at least 1). 4
  // threads for 2 worlds: 2 each; 3 threads for 2 worlds: 1 each, the third
  // thread idle.
  int num_threads = 1;
  // Called with (world-steps done, steps x strategies), about a hundred
  // times, possibly from a worker thread, one call at a time; see progress.h.
  ProgressCallback progress;
  // Record the run for replay.html (replay_recorder.h): every world's steps,
  // their candidates (the planner's), estimates and particle subsamples,
  // encoded at the end. nullopt: no replay.
  std::optional<ReplayOptions> replay;

  bool IsValid(std::string* why) const;
};

// Seconds spent in each part of the tracking loop.
struct DemoTiming {
  double filter = 0.0;  // Predict, Update, reading the beliefs, simulating the measurements
  double metric = 0.0;  // inside the error metric
  double build = 0.0;   // the valid-track builder outside the metric (visibility, packing)
  double assign = 0.0;  // inside the assigners (greedy's warm start included)

  double total() const { return filter + metric + build + assign; }
  DemoTiming& operator+=(const DemoTiming& other);
};

// One step of one world.
struct DemoStepRecord {
  int step = 0;              // 1 .. steps
  int strategy = 0;          // index into DemoResult::strategies
  int candidates = 0;        // valid tracks available (under delta_0)
  int valid_tracks = 0;      // tracks in the strategy's assignment
  int greedy_tracks = 0;     // greedy's count on the same candidates
  double total_error = 0.0;  // the assigned tracks' errors summed, in the metric's unit
  int tracked_targets = 0;   // targets whose filter fused >= 1 measurement
  int weight_collapses = 0;  // filters that re-spread their particles (filter.h)
  // Targets of the previous step's assignment whose pair changed or that
  // lost their pair (CountReassignments); 0 at step 1.
  int reassignments = 0;
  double rmse = 0.0;   // sqrt(mean over targets |estimate - truth|^2), m
  DemoTiming seconds;  // this step's time
};

struct DemoStrategySummary {
  std::string name;
  int steps = 0;
  double mean_valid_tracks = 0.0;
  double mean_greedy_tracks = 0.0;
  double mean_candidates = 0.0;
  // sqrt(mean over all target-steps of |estimate - truth|^2), m.
  double rmse = 0.0;
  // Sum over steps of (targets - tracked_targets).
  long long untracked_target_steps = 0;
  // Updates whose particles all had zero likelihood, so the filter re-spread
  // them (UpdateReport::weight_collapse): a measurement far from the belief.
  long long weight_collapses = 0;
  // Sum over steps of DemoStepRecord::reassignments: the paper's count
  // (4.2: 2,206 for its algorithm against greedy's 61,241).
  long long reassignments = 0;
  DemoTiming seconds;  // totals over the run
  double assign_seconds_per_step() const;
};

// The last step of the last strategy's world, for the scene picture.
struct DemoSnapshot {
  std::string strategy;
  int step = 0;
  std::vector<Vec2> true_positions;   // one per target
  std::vector<TargetBelief> beliefs;  // after the step's update
  std::vector<SnapshotTrack> tracks;  // the step's assignment
};

struct DemoResult {
  std::string scenario_name;
  int steps = 0;
  std::uint64_t seed = 0;
  std::string metric;
  double threshold = 0.0;
  int particles_per_target = 0;
  int num_targets = 0;
  Scene scene;
  Region region;                                // where the targets move
  std::vector<DemoStrategySummary> strategies;  // in the scenario's order
  // steps x strategies records, step-major: records[(step - 1) * S + s].
  std::vector<DemoStepRecord> records;
  DemoSnapshot snapshot;
  // The replay's bytes (ReplayRecorder::Encode), when options.replay asked
  // for one; else empty.
  std::string replay;
  double wall_seconds = 0.0;  // the whole RunDemo call
  // The tracking loop's wall time: the lanes' (docs/cli.md), less the
  // longest any lane spent building its worlds. wall_seconds - loop_seconds
  // is RunDemo's setup: the truth, the worlds, the records and the replay.
  double loop_seconds = 0.0;

  // 100 (mean valid(2-local) - mean valid(greedy)) / mean valid(greedy),
  // across the two worlds; nullopt when either strategy is missing or
  // greedy's mean is 0.
  std::optional<double> ImprovementPercent() const;
  // The same on the same candidates, in the 2-local world: its valid tracks
  // against greedy's on its own candidates. nullopt as above.
  std::optional<double> PairedImprovementPercent() const;
  // The summary of `name`, or null.
  const DemoStrategySummary* Find(const std::string& name) const;
};

// Runs the demo (warning 1 for the errors).
DemoResult RunDemo(const DemoScenario& scenario, const DemoOptions& options = {});

// summary.json: {"scenario", "steps", "seed", "metric", "threshold",
// "cameras", "targets", "particles_per_target", "strategies": {name:
// {"mean_valid_tracks", "mean_greedy_tracks", "mean_candidates", "rmse",
// "untracked_target_steps", "weight_collapses", "reassignments",
// "assign_seconds_per_step",
// "seconds": {"filter",
// "metric", "build", "assign"}}}, "improvement_percent",
// "paired_improvement_percent" (null when undefined), "wall_seconds",
// "loop_seconds"}. An
// infinite threshold (`threshold: .inf`) is written as null: JSON has no
// infinity.
std::string DemoSummaryJson(const DemoResult& result);
// steps.csv: one row per step and strategy, step-major, under the header
// step,strategy,candidates,valid_tracks,greedy_tracks,tracked_targets,rmse,
// assign_seconds,filter_seconds,metric_seconds,build_seconds,weight_collapses,
// total_error,reassignments.
std::string DemoStepsCsv(const DemoResult& result);
// The terminal table: per strategy the mean valid tracks per step, greedy's
// on the same candidates, untracked target-steps, reassignments, RMSE and
// assignment time,
// then the improvement and where the time went.
std::string DemoTable(const DemoResult& result);
// steps.csv, summary.json, scene.png/.svg (the snapshot, like Fig. 14 left),
// valid_tracks.png/.svg (valid tracks per step per strategy, Fig. 14
// centre and right) and, when the run recorded one, replay.html
// (replay_page.h). The four pictures are drawn side by side on up to
// `num_threads` threads of the shared pool (foa/parallel.h); the files are
// the same for any count.
OutputFolder DemoOutputs(const DemoResult& result, int num_threads = 1);

}  // namespace foa::simulation
