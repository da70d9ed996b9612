// AttentionPlanner: one step of focus of attention in one call — beliefs
// in, a pair assignment out. It is the loop a tracker runs every step:
//
//   1. ValidTrackBuilder: the candidate tracks under delta_0 (field of view,
//      range and occlusion come from the scene's sensors and occluders);
//   2. the warm start: greedy on those candidates (the paper's Table 3, the
//      start of Table 4's local search), or the previous step's assignment
//      (its tracks that are still candidates), for stable reassignment;
//   3. the assigner from that warm start, with the objective, time limit,
//      bound and switch cost of the options.
//
//   foa::MetricRegistry metrics;
//   foa::AssignerRegistry assigners;
//   foa::plugins::RegisterBuiltins(metrics, assigners);
//   foa::AttentionPlanner::Options options;
//   options.metric = "posterior-det";
//   options.assigner = "lagrangian";
//   options.objective = foa::Objective::kMinError;
//   options.builder.threshold = 0.05;
//   foa::AttentionPlanner planner(options, metrics, assigners);  // names checked here
//   for (;;) {
//     foa::AttentionPlanner::Summary plan = planner.Plan(scene, beliefs);
//     for (const foa::CandidateTrack& track : plan.tracks) { ... }  // who measures whom
//   }
//
// Warnings:
//  1. The constructor throws InputError for an unknown name, a parameter
//     the assigner does not take, an objective it does not support, or
//     invalid options (source "planner", location the option's name).
//     Plan() reports outcomes in the assignment's status, as Assigner does:
//     a precondition the step fails (line-2approx on cameras off a line) is
//     kPreconditionFailed with the assigner's message and no tracks; it
//     passes the builder's InputErrors through (limits, Build()).
//  2. Plan() is not const: the planner keeps its builder's scratch between
//     steps, and with WarmStart::kPrevious the last assignment, target k
//     being beliefs[k] at every step; call
//     Reset() when the target list changes. One planner serves one
//     tracker; use one per thread.
//  3. The answer has at least as many tracks as the warm start: every
//     built-in assigner improves on what it is given (tested for each).
#pragma once

#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/error_metric.h"
#include "foa/registry.h"
#include "foa/scene.h"
#include "foa/target_belief.h"
#include "foa/valid_track_builder.h"

namespace foa {

class AttentionPlanner {
 public:
  enum class WarmStart {
    kGreedy,    // greedy on the step's candidates
    kPrevious,  // the previous step's tracks that are still candidates
  };

  struct Options {
    std::string metric = "posterior-det";  // a name of the metric registry
    std::string assigner = "2-local";      // a name of the assigner registry
    Parameters assigner_parameters;        // by name, e.g. {"gap", 1e-3}
    Objective objective = Objective::kMaxTracks;
    // delta_0 (threshold), the threads (also the assigner's, over the
    // candidates' components) and the memory limits.
    ValidTrackBuilder::Options builder;
    WarmStart warm_start = WarmStart::kGreedy;
    // With kPrevious: a target keeping its previous pair costs this much
    // less (AssignmentProblem::switch_cost), in [0, kMaxTrackError].
    double switch_cost = 0.0;
    // The assigner's wall-clock budget per step, s, > 0.
    double time_limit_seconds = std::numeric_limits<double>::infinity();
    // Prove how far each answer may be from the optimum (stats.gap).
    bool bound = false;

    // False, with the offending option's name first in *why, for values out
    // of range.
    bool IsValid(std::string* why) const;
  };

  struct Summary {
    // The candidate tracks under the threshold that the assigner chose from
    // (assignment.track_ids are ids in it): for a caller that shows or
    // checks the choice, at no cost to one that drops it.
    CandidateSet candidates;
    int num_candidates = 0;
    int warm_start_tracks = 0;  // tracks of the warm start handed to the assigner
    AssignmentResult assignment;
    // The assignment's tracks, ordered by target: the sensors to task.
    std::vector<CandidateTrack> tracks;
    double metric_seconds = 0.0;  // inside the metric, summed over threads
    double build_seconds = 0.0;   // wall time of the builder, the metric included
    double assign_seconds = 0.0;  // the warm start and the assigner

    // One line: candidates, warm start, the assignment's brief report, times.
    std::string BriefReport() const;
  };

  AttentionPlanner(Options options, const MetricRegistry& metrics,
                   const AssignerRegistry& assigners);

  // One step on the sensors of `scene` and one belief per target.
  Summary Plan(const Scene& scene, std::span<const TargetBelief> beliefs);
  // The same into *plan, whose candidates' storage is reused: a loop that
  // keeps one Summary takes no new memory for its candidates once they stop
  // growing (ValidTrackBuilder, warning 5).
  void Plan(const Scene& scene, std::span<const TargetBelief> beliefs, Summary* plan);

  // Forgets the previous assignment (a new track list, a restart).
  void Reset() { previous_.clear(); }

  const Options& options() const { return options_; }

 private:
  Options options_;
  std::unique_ptr<ErrorMetric> metric_;
  std::unique_ptr<Assigner> greedy_;    // the warm start; null with kPrevious
  std::unique_ptr<Assigner> assigner_;  // null when it is greedy from greedy
  ValidTrackBuilder builder_;
  ValidTrackBuilder::Workspace builder_workspace_;  // the threads' lists, kept between steps
  std::vector<CandidateTrack> previous_;  // the last assignment, for kPrevious
};

}  // namespace foa
