// Assigner conformance kit: the GoogleTest checks every Assigner must pass,
// built-in or plugin. Run it on your own assigner with the seeded instances
// of foa/testing/random_instances.h:
//
//   TEST(MyAssignerTest, Conforms) {
//     MyAssigner assigner;
//     for (std::uint64_t seed = 0; seed < 20; ++seed) {
//       foa::CandidateSet candidates = foa::testing::RandomCandidates(8, 4, 0.3, seed);
//       for (foa::Objective objective : {foa::Objective::kMaxTracks, foa::Objective::kMinError}) {
//         foa::testing::ExpectAssignerConformance(
//             assigner, {.candidates = candidates, .objective = objective});
//       }
//     }
//   }
//
// What it checks:
//  * an unsupported objective gives kUnsupportedObjective, a message and no
//    tracks; a missing scene, when the traits need one, kPreconditionFailed;
//  * otherwise the status is kSolved (or kTimeLimitReached under a finite
//    time limit), any other status carries a message;
//  * the answer is a packing of candidate ids, ordered by target, and its
//    figures (count, total and max error, untracked targets, seconds) agree
//    with the ids;
//  * proven bounds (stats.upper_bound, lower_bound, gap) hold against the
//    brute-force optimum, and a gap of 0 means the answer is optimal;
//  * when solved, against the brute-force optimum: an exact assigner proves
//    optimality and matches the optimal count and total error; an
//    approximate one stays within its declared max_tracks_ratio (kMaxTracks)
//    or, tracking as many targets as the optimum, its min_error_ratio
//    (kMinError);
//  * with a warm start, stats.reassignments counts its tracks the answer
//    does not keep.
// ExpectRepeatable() checks that the answer does not change from one call
// to the next, nor (for a decomposable assigner) with the thread count.
//
// Warnings:
//  1. ExpectAssignerConformance() runs the exponential brute force
//     (brute_force.h): give it tiny instances, a handful of targets and a few
//     dozen candidates. ExpectConsistentResult() has no such limit.
//  2. Header-only and depends on GoogleTest: include it from tests only.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/candidate_set.h"
#include "foa/testing/brute_force.h"

namespace foa::testing {

// Relative tolerance for sums of errors recomputed in another order.
inline constexpr double kErrorTolerance = 1e-9;

inline double ErrorSlack(double value) { return kErrorTolerance * (1.0 + std::abs(value)); }

// The answer is a packing and the result's figures are those of its ids.
inline void ExpectConsistentResult(const AssignmentProblem& problem,
                                   const AssignmentResult& result) {
  const CandidateSet& candidates = problem.candidates;
  std::string why;
  ASSERT_TRUE(IsPacking(candidates, result.track_ids, &why)) << why;
  EXPECT_EQ(result.num_tracks, static_cast<int>(result.track_ids.size()));
  double total = 0.0;
  double max = 0.0;
  std::vector<bool> tracked(candidates.num_targets(), false);
  for (std::size_t i = 0; i < result.track_ids.size(); ++i) {
    const CandidateTrack& track = candidates[result.track_ids[i]];
    if (i > 0) {
      EXPECT_LT(candidates[result.track_ids[i - 1]].target, track.target)
          << "track ids are not ordered by target";
    }
    total += track.error;
    max = std::max(max, track.error);
    tracked[track.target] = true;
  }
  EXPECT_NEAR(result.total_error, total, ErrorSlack(total));
  EXPECT_EQ(result.max_error, max);
  std::vector<int> untracked;
  for (int target = 0; target < candidates.num_targets(); ++target) {
    if (!tracked[target]) untracked.push_back(target);
  }
  EXPECT_EQ(result.untracked_targets, untracked);
  EXPECT_TRUE(std::isfinite(result.seconds) && result.seconds >= 0) << result.seconds;
  if (result.status != SolveStatus::kSolved) {
    EXPECT_FALSE(result.message.empty()) << SolveStatusName(result.status) << " without a message";
  }
}

// Solves `problem` with `assigner` and holds the result to the assigner's
// traits and to the brute-force optimum. Tiny instances only (warning 1).
inline void ExpectAssignerConformance(const Assigner& assigner, const AssignmentProblem& problem) {
  const AssignerTraits traits = assigner.traits();
  SCOPED_TRACE(std::string("assigner '") + traits.summary + "', objective " +
               ObjectiveName(problem.objective));
  const AssignmentResult result = assigner.Solve(problem);
  ExpectConsistentResult(problem, result);

  if (!traits.Supports(problem.objective)) {
    EXPECT_EQ(result.status, SolveStatus::kUnsupportedObjective);
    EXPECT_EQ(result.num_tracks, 0);
    return;
  }
  if (traits.needs_scene && problem.scene == nullptr) {
    EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
    EXPECT_EQ(result.num_tracks, 0);
    return;
  }
  if (std::isinf(problem.time_limit_seconds)) {
    ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  } else {
    ASSERT_TRUE(result.status == SolveStatus::kSolved ||
                result.status == SolveStatus::kTimeLimitReached)
        << SolveStatusName(result.status) << ": " << result.message;
  }

  const AssignerStats& stats = result.stats;
  if (result.status == SolveStatus::kSolved && !problem.initial.empty()) {
    const int kept =
        static_cast<int>(std::count_if(problem.initial.begin(), problem.initial.end(), [&](int id) {
          return std::find(result.track_ids.begin(), result.track_ids.end(), id) !=
                 result.track_ids.end();
        }));
    EXPECT_EQ(stats.reassignments, static_cast<int>(problem.initial.size()) - kept)
        << "reassignments must count the warm start's tracks the answer drops or changes";
  }
  const bool bounded = stats.upper_bound || stats.lower_bound || stats.gap;
  // A stopped search promises nothing more than its bounds.
  if (result.status != SolveStatus::kSolved && !bounded) return;
  const BruteForceOptimum optimum = SolveByBruteForce(problem.candidates);
  // Proven bounds hold, and a zero gap proves the answer optimal.
  if (stats.upper_bound) {
    EXPECT_GE(*stats.upper_bound, optimum.num_tracks) << "the count bound is below the optimum";
  }
  if (stats.lower_bound && result.num_tracks == optimum.num_tracks) {
    EXPECT_LE(*stats.lower_bound, optimum.total_error + ErrorSlack(optimum.total_error))
        << "the error bound is above the optimum";
  }
  if (stats.gap) {
    EXPECT_GE(*stats.gap, 0.0);
    if (*stats.gap == 0.0) {
      EXPECT_EQ(result.num_tracks, optimum.num_tracks) << "gap 0 but not the most tracks";
      if (problem.objective == Objective::kMinError) {
        EXPECT_NEAR(result.total_error, optimum.total_error, ErrorSlack(optimum.total_error))
            << "gap 0 but not the least error";
      }
    }
  }
  if (result.status != SolveStatus::kSolved) return;
  if (traits.exact) {
    ASSERT_TRUE(result.stats.proven_optimal.value_or(false))
        << "an exact assigner solved a tiny instance without proving optimality";
    EXPECT_EQ(result.num_tracks, optimum.num_tracks);
    EXPECT_NEAR(result.total_error, optimum.total_error, ErrorSlack(optimum.total_error));
  }
  if (traits.max_tracks_ratio && problem.objective == Objective::kMaxTracks) {
    EXPECT_LE(optimum.num_tracks, *traits.max_tracks_ratio * result.num_tracks)
        << "optimum " << optimum.num_tracks << " tracks, answer " << result.num_tracks
        << ", declared ratio " << *traits.max_tracks_ratio;
  }
  if (traits.min_error_ratio && problem.objective == Objective::kMinError) {
    EXPECT_EQ(result.num_tracks, optimum.num_tracks);
    EXPECT_LE(result.total_error,
              *traits.min_error_ratio * optimum.total_error + ErrorSlack(optimum.total_error))
        << "optimum error " << optimum.total_error << ", declared ratio "
        << *traits.min_error_ratio;
  }
}

// Solves `problem` twice, and for a decomposable assigner also on 4 threads:
// the same tracks every time. Any size.
inline void ExpectRepeatable(const Assigner& assigner, const AssignmentProblem& problem) {
  const AssignmentResult first = assigner.Solve(problem);
  const AssignmentResult again = assigner.Solve(problem);
  EXPECT_EQ(first.status, again.status);
  EXPECT_EQ(first.track_ids, again.track_ids) << "two calls on one problem gave different tracks";
  if (assigner.traits().decomposable) {
    AssignmentProblem threaded = problem;
    threaded.num_threads = 4;
    EXPECT_EQ(assigner.Solve(threaded).track_ids, first.track_ids)
        << "4 threads gave other tracks than 1";
  }
}

}  // namespace foa::testing
