// Stable reassignment (AssignmentProblem::switch_cost) through every
// built-in assigner that reads the candidates: the figures it reports, and
// exact's answer against a brute-force search over the objective as stated
// ("a target that keeps its previous pair costs C less"), which is not the
// penalized errors Solve() hands the assigners.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/plugins/builtins.h"
#include "foa/registry.h"
#include "foa/testing/assigner_conformance.h"
#include "foa/testing/brute_force.h"
#include "foa/testing/random_instances.h"

namespace foa {
namespace {

const AssignerRegistry& Builtins() { return plugins::Builtins().assigners; }

// A previous step's answer: the optimum under random costs, so a packing
// that this step's errors would mostly not choose.
std::vector<int> PreviousPacking(const CandidateSet& candidates, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> cost(candidates.size());
  for (double& c : cost) c = testing::Uniform01(rng);
  return testing::SolveByBruteForce(candidates, [&cost](int id) { return cost[id]; }).track_ids;
}

struct Case {
  CandidateSet candidates;
  std::vector<int> previous;
};

std::vector<Case> SmallCases() {
  std::vector<Case> cases;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    CandidateSet candidates = testing::RandomCandidates(6 + static_cast<int>(seed % 3),
                                                        2 + static_cast<int>(seed % 3), 0.3, seed);
    std::vector<int> previous = PreviousPacking(candidates, seed + 100);
    cases.push_back({std::move(candidates), std::move(previous)});
  }
  return cases;
}

int Kept(const std::vector<int>& previous, const std::vector<int>& answer) {
  int kept = 0;
  for (int id : answer) kept += std::count(previous.begin(), previous.end(), id) > 0 ? 1 : 0;
  return kept;
}

TEST(SwitchCostTest, ExactIsOptimalForTheErrorLessTheSwitchCostOfKeptTracks) {
  const std::unique_ptr<Assigner> exact = Builtins().Create("exact");
  for (const Case& c : SmallCases()) {
    for (double switch_cost : {0.05, 0.3, 2.0}) {
      SCOPED_TRACE("switch cost " + std::to_string(switch_cost));
      std::vector<bool> was_kept(c.candidates.size(), false);
      for (int id : c.previous) was_kept[id] = true;
      const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(
          c.candidates,
          [&](int id) { return c.candidates[id].error - (was_kept[id] ? switch_cost : 0.0); });
      const AssignmentResult result = exact->Solve({.candidates = c.candidates,
                                                    .objective = Objective::kMinError,
                                                    .initial = c.previous,
                                                    .switch_cost = switch_cost});
      ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
      ASSERT_EQ(result.num_tracks, optimum.num_tracks);
      const int kept = Kept(c.previous, result.track_ids);
      EXPECT_NEAR(result.total_error - switch_cost * kept, optimum.total_error,
                  testing::ErrorSlack(optimum.total_error));
    }
  }
}

TEST(SwitchCostTest, AHighSwitchCostKeepsAMaximumPreviousPacking) {
  const std::unique_ptr<Assigner> exact = Builtins().Create("exact");
  for (const Case& c : SmallCases()) {
    const testing::BruteForceOptimum most = testing::SolveByBruteForce(c.candidates);
    if (static_cast<int>(c.previous.size()) != most.num_tracks) continue;
    // Errors are below 1 and there are at most 4 targets: keeping any
    // previous track is worth more than any error saved by a switch.
    const AssignmentResult result = exact->Solve({.candidates = c.candidates,
                                                  .objective = Objective::kMinError,
                                                  .initial = c.previous,
                                                  .switch_cost = 5.0});
    EXPECT_EQ(*result.stats.reassignments, 0);
    EXPECT_EQ(Kept(c.previous, result.track_ids), most.num_tracks);
  }
}

TEST(SwitchCostTest, EveryCandidateReadingAssignerReportsItsReassignmentsAndPenalty) {
  for (const std::string& name : Builtins().names()) {
    const std::unique_ptr<Assigner> assigner = Builtins().Create(name);
    const AssignerTraits traits = assigner->traits();
    if (traits.needs_scene) continue;
    const Objective objective =
        traits.supports_min_error ? Objective::kMinError : Objective::kMaxTracks;
    SCOPED_TRACE(name);
    for (const Case& c : SmallCases()) {
      const double switch_cost = 0.25;
      const AssignmentProblem problem{.candidates = c.candidates,
                                      .objective = objective,
                                      .initial = c.previous,
                                      .bound = true,
                                      .switch_cost = switch_cost};
      const AssignmentResult result = assigner->Solve(problem);
      testing::ExpectConsistentResult(problem, result);
      ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
      const int kept = Kept(c.previous, result.track_ids);
      ASSERT_TRUE(result.stats.reassignments && result.stats.penalized_error);
      EXPECT_EQ(*result.stats.reassignments, static_cast<int>(c.previous.size()) - kept);
      const double penalized = result.total_error + switch_cost * (result.num_tracks - kept);
      EXPECT_NEAR(*result.stats.penalized_error, penalized, testing::ErrorSlack(penalized));
      // The bounds are about the penalized objective: at the optimal count,
      // never above its optimum (the stated objective plus C per track).
      std::vector<bool> was_kept(c.candidates.size(), false);
      for (int id : c.previous) was_kept[id] = true;
      const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(
          c.candidates,
          [&](int id) { return c.candidates[id].error - (was_kept[id] ? switch_cost : 0.0); });
      ASSERT_TRUE(result.stats.upper_bound && result.stats.gap);
      EXPECT_GE(*result.stats.upper_bound, optimum.num_tracks);
      if (result.stats.lower_bound && result.num_tracks == optimum.num_tracks) {
        const double best = optimum.total_error + switch_cost * optimum.num_tracks;
        EXPECT_LE(*result.stats.lower_bound, best + testing::ErrorSlack(best));
      }
    }
  }
}

}  // namespace
}  // namespace foa
