// ValidTrackBuilder: the candidate tracks of one time step — every (a, b, k)
// whose sensors both see target k and whose error is at most the threshold
// delta_0 (paper 3.5's valid tracks).
//
// Visibility (range, field of view, occlusion) is decided per (sensor,
// target) before any pair is formed — the paper's "delete all triples that
// contain both c_i and t_j" — so each target costs one visibility test per
// sensor, and the metric rates the m (m - 1) / 2 pairs of the m sensors that
// see it: O(targets x sensors x occluder vertices) for visibility, plus the
// metric's cost. The metric is called once per chunk of targets
// (ErrorMetric::EvaluateBatch, whose default calls EvaluatePairs per
// target): one chunk with one thread, four a thread with more, a chunk
// ending early when its pairs would pass 2^18 (so that its scratch stays in
// cache; a target with more pairs is a chunk alone) or
// max_pairs_per_target. A target seen by fewer than two sensors has no
// pairs and is not in any chunk.
//
//   foa::ValidTrackBuilder::Options options;
//   options.threshold = 2.0;
//   options.num_threads = 4;
//   foa::ValidTrackBuilder::Summary summary;
//   foa::CandidateSet candidates =
//       foa::ValidTrackBuilder(options).Build(scene, beliefs, metric, &summary);
//
// Warnings:
//  1. The output is deterministic: ordered by target, then by (a, b), the
//     same for any thread count.
//  2. Pairs with an infinite error, or one above kMaxTrackError, are never
//     candidates, whatever the threshold.
//  3. A metric that returns NaN or a negative error breaks its contract:
//     Build throws foa::InvariantError (FOA_CHECK), from any thread count.
//  4. Memory is bounded by the limits in Options: a target whose visible
//     sensors make more than max_pairs_per_target pairs, or more than
//     max_candidates kept in all, throws foa::InputError (source "scene",
//     location "/targets/<k>") before the memory is taken.
//  5. A caller that builds every step (AttentionPlanner does) keeps one
//     CandidateSet and one Workspace and calls the second Build: the threads'
//     lists and the set's arrays are then reused, and a step takes no new
//     memory once the candidates stop growing. Between steps the caller then
//     holds both, about 60 bytes a candidate (at 10^5 cameras, 1.9 million
//     candidates, 115 MB), the peak of a step anyway. Taken afresh each
//     step, the same memory is faulted in again whenever the allocator has
//     returned it to the system: at 10^5 cameras with two threads that made
//     the builder 2.5 to 3 times as slow in 9 of 32 runs
//     (docs/PERFORMANCE.md).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "foa/candidate_set.h"
#include "foa/error_metric.h"
#include "foa/scene.h"
#include "foa/target_belief.h"

namespace foa {

class ValidTrackBuilder {
 public:
  struct Options {
    // delta_0: the largest error of a valid track, >= 0; +inf keeps every
    // finite-error pair of sensors that both see the target.
    double threshold = std::numeric_limits<double>::infinity();
    // Threads over targets, >= 1, on foa's shared pool (foa/parallel.h).
    int num_threads = 1;
    // The most sensor pairs one target may have, >= 1: m visible sensors
    // make m (m - 1) / 2 pairs, 8 bytes of scratch each. A metric call
    // rates at most this many pairs (a chunk of targets ends before it).
    long long max_pairs_per_target = 10'000'000;
    // The most candidates kept over all targets, >= 1: 24 bytes each.
    long long max_candidates = 100'000'000;

    bool IsValid(std::string* why) const;
  };

  // What one Build() did, where the time went.
  struct Summary {
    long long pairs_rated = 0;  // pairs of visible sensors the metric rated
    int candidates = 0;         // of them, those kept
    // Inside the metric, summed over the threads: with n threads the wall
    // time in the metric is about metric_seconds / n.
    double metric_seconds = 0.0;
    double seconds = 0.0;  // wall time of Build()
  };

  // What the second Build keeps between calls: each thread's list of kept
  // tracks and the per-target runs into them. Opaque; one per caller.
  class Workspace {
   private:
    friend class ValidTrackBuilder;
    std::vector<std::vector<CandidateTrack>> lists_;
    std::vector<int> run_list_;
    std::vector<std::int64_t> run_start_;
    std::vector<std::span<const CandidateTrack>> runs_;
  };

  ValidTrackBuilder() = default;
  explicit ValidTrackBuilder(Options options);

  const Options& options() const { return options_; }

  // The candidates; `summary`, when not null, receives the figures.
  CandidateSet Build(const Scene& scene, std::span<const TargetBelief> beliefs,
                     const ErrorMetric& metric, Summary* summary = nullptr) const;
  // The same into *candidates, in its storage (CandidateSet::Rebuild), with
  // the scratch of *workspace (warning 5).
  void Build(const Scene& scene, std::span<const TargetBelief> beliefs, const ErrorMetric& metric,
             CandidateSet* candidates, Workspace* workspace, Summary* summary = nullptr) const;

 private:
  Options options_;
};

}  // namespace foa
