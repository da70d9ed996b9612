// The Assigner base class: what Solve() checks and computes around every
// algorithm, shown with a scripted assigner that returns a fixed answer.
#include "foa/assigner.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "foa/check.h"

namespace foa {
namespace {

class ScriptedAssigner : public Assigner {
 public:
  explicit ScriptedAssigner(std::vector<int> answer, bool needs_scene = false)
      : answer_(std::move(answer)), needs_scene_(needs_scene) {}

  AssignerTraits traits() const override {
    AssignerTraits traits;
    traits.supports_max_tracks = true;
    traits.needs_scene = needs_scene_;
    return traits;
  }

 protected:
  std::vector<int> Assign(const AssignmentProblem&, AssignmentResult*) const override {
    return answer_;
  }

 private:
  std::vector<int> answer_;
  bool needs_scene_;
};

// Sensors 0..5, targets 0..3.
CandidateSet Candidates() {
  return CandidateSet(6, 4, {{0, 1, 2, 0.5}, {2, 3, 0, 1.5}, {0, 2, 1, 0.25}, {4, 5, 1, 2.0}});
}

TEST(AssignerTest, FillsTheFiguresOrderedByTarget) {
  const CandidateSet candidates = Candidates();
  const AssignmentResult result = ScriptedAssigner({0, 3, 1}).Solve({.candidates = candidates});
  EXPECT_EQ(result.status, SolveStatus::kSolved);
  // Targets of ids 0, 3, 1 are 2, 1, 0: ordered by target the ids are 1, 3, 0.
  EXPECT_EQ(result.track_ids, (std::vector<int>{1, 3, 0}));
  EXPECT_EQ(result.num_tracks, 3);
  EXPECT_DOUBLE_EQ(result.total_error, 0.5 + 2.0 + 1.5);
  EXPECT_DOUBLE_EQ(result.max_error, 2.0);
  EXPECT_EQ(result.untracked_targets, (std::vector<int>{3}));
  EXPECT_GE(result.seconds, 0.0);
}

TEST(AssignerTest, AnEmptyAnswerHasZeroErrorsAndEveryTargetUntracked) {
  const CandidateSet candidates = Candidates();
  const AssignmentResult result = ScriptedAssigner({}).Solve({.candidates = candidates});
  EXPECT_EQ(result.num_tracks, 0);
  EXPECT_EQ(result.total_error, 0.0);
  EXPECT_EQ(result.max_error, 0.0);
  EXPECT_EQ(result.untracked_targets, (std::vector<int>{0, 1, 2, 3}));
}

TEST(AssignerTest, ReportsAnUnsupportedObjectiveWithoutRunning) {
  const CandidateSet candidates = Candidates();
  const AssignmentResult result =
      ScriptedAssigner({0}).Solve({.candidates = candidates, .objective = Objective::kMinError});
  EXPECT_EQ(result.status, SolveStatus::kUnsupportedObjective);
  EXPECT_NE(result.message.find("min-error"), std::string::npos);
  EXPECT_TRUE(result.track_ids.empty());
}

TEST(AssignerTest, ReportsAMissingSceneAsAFailedPrecondition) {
  const CandidateSet candidates = Candidates();
  const AssignmentResult result =
      ScriptedAssigner({0}, /*needs_scene=*/true).Solve({.candidates = candidates});
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_TRUE(result.track_ids.empty());
}

TEST(AssignerTest, RefusesAWarmStartThatIsNotAPacking) {
  const CandidateSet candidates = Candidates();
  // Candidates 0 and 2 share sensor 0.
  const AssignmentResult result =
      ScriptedAssigner({0}).Solve({.candidates = candidates, .initial = {0, 2}});
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_NE(result.message.find("conflicts"), std::string::npos);
}

TEST(AssignerTest, AnAnswerThatIsNotAPackingIsABrokenInvariant) {
  const CandidateSet candidates = Candidates();
  EXPECT_THROW(ScriptedAssigner({0, 2}).Solve({.candidates = candidates}), InvariantError);
  EXPECT_THROW(ScriptedAssigner({7}).Solve({.candidates = candidates}), InvariantError);
}

TEST(AssignerTest, ASwitchCostPenalizesEveryTrackNotKept) {
  const CandidateSet candidates = Candidates();
  // The previous step tracked targets 2 (id 0) and 0 (id 1); this answer
  // keeps target 2, drops target 0 and newly tracks target 1 (id 3).
  const AssignmentResult result = ScriptedAssigner({0, 3}).Solve(
      {.candidates = candidates, .initial = {0, 1}, .switch_cost = 0.5});
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_DOUBLE_EQ(result.total_error, 0.5 + 2.0);  // the true errors
  ASSERT_TRUE(result.stats.penalized_error.has_value());
  EXPECT_DOUBLE_EQ(*result.stats.penalized_error, 0.5 + (2.0 + 0.5));
  ASSERT_TRUE(result.stats.reassignments.has_value());
  EXPECT_EQ(*result.stats.reassignments, 1);  // target 0 lost its pair
}

TEST(AssignerTest, AWarmStartAloneCountsReassignmentsWithoutPenalty) {
  const CandidateSet candidates = Candidates();
  const AssignmentResult result =
      ScriptedAssigner({2}).Solve({.candidates = candidates, .initial = {0, 1}});
  EXPECT_EQ(*result.stats.reassignments, 2);  // both previous targets lost their pairs
  EXPECT_FALSE(result.stats.penalized_error.has_value());
  EXPECT_FALSE(
      ScriptedAssigner({2}).Solve({.candidates = candidates}).stats.reassignments.has_value());
}

TEST(AssignerTest, AnAssignerReadingTheSceneRefusesASwitchCost) {
  const CandidateSet candidates = Candidates();
  const Scene scene;
  const AssignmentResult result =
      ScriptedAssigner({0}, /*needs_scene=*/true)
          .Solve({.candidates = candidates, .scene = &scene, .initial = {0}, .switch_cost = 1.0});
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_NE(result.message.find("switch cost"), std::string::npos);
  EXPECT_TRUE(result.track_ids.empty());
}

TEST(CountReassignmentsTest, ComparesPairsRegardlessOfOrderAndCountsDroppedTargets) {
  const std::vector<CandidateTrack> previous = {{0, 1, 0, 0.5}, {2, 3, 1, 0.5}, {4, 5, 2, 0.5}};
  // Target 0 keeps {0, 1}, target 1 moves to {2, 4}, target 2 is dropped,
  // target 3 is new (not a reassignment).
  const std::vector<CandidateTrack> current = {{1, 0, 0, 0.9}, {2, 4, 1, 0.1}, {3, 5, 3, 0.2}};
  EXPECT_EQ(CountReassignments(previous, current), 2);
  EXPECT_EQ(CountReassignments(previous, previous), 0);
  EXPECT_EQ(CountReassignments({}, current), 0);
}

// A decomposable assigner that records the problems Solve() hands it and
// answers with nothing, reporting the figures "calls" (1) and "candidates"
// (their count, as a real quantity), and proven_optimal true exactly when a
// problem has more than one candidate.
class RecordingAssigner : public Assigner {
 public:
  AssignerTraits traits() const override {
    AssignerTraits traits;
    traits.supports_max_tracks = true;
    traits.decomposable = true;
    return traits;
  }

  mutable std::vector<const CandidateSet*> candidates_seen;
  mutable std::vector<double> time_limits_seen;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override {
    candidates_seen.push_back(&problem.candidates);
    time_limits_seen.push_back(problem.time_limit_seconds);
    result->stats.figures.Set("calls", 1);
    result->stats.figures.Set("candidates", static_cast<double>(problem.candidates.size()));
    result->stats.proven_optimal = problem.candidates.size() > 1;
    return {};
  }
};

TEST(AssignerTest, OneComponentIsSolvedWholeInTheTimeLeft) {
  const CandidateSet candidates = Candidates();  // one component of 3 targets
  const RecordingAssigner assigner;
  const AssignmentResult result =
      assigner.Solve({.candidates = candidates, .time_limit_seconds = 10.0});
  ASSERT_EQ(assigner.candidates_seen.size(), 1u);
  EXPECT_EQ(assigner.candidates_seen[0], &candidates);  // not a copy
  EXPECT_LT(assigner.time_limits_seen[0], 10.0);        // less the labelling's time
  EXPECT_EQ(result.stats.components, 1);
  EXPECT_EQ(result.stats.largest_component, 3);
}

TEST(AssignerTest, ComponentsAreSolvedAlone) {
  // Target 0 on sensors 0, 1; targets 1 and 2 on sensors 2, 3, 4.
  const CandidateSet candidates(6, 4, {{0, 1, 0, 0.5}, {2, 3, 1, 1.0}, {2, 4, 2, 1.0}});
  const RecordingAssigner assigner;
  const AssignmentResult result = assigner.Solve({.candidates = candidates});
  ASSERT_EQ(assigner.candidates_seen.size(), 2u);
  EXPECT_NE(assigner.candidates_seen[0], &candidates);
  EXPECT_EQ(result.stats.components, 2);
  EXPECT_EQ(result.stats.largest_component, 2);
}

// The parts' figures add up; proven_optimal holds only if it holds for
// each part (the part of target 0 has one candidate, so not there).
TEST(AssignerTest, ThePartsFiguresAreSummed) {
  const CandidateSet candidates(6, 4, {{0, 1, 0, 0.5}, {2, 3, 1, 1.0}, {2, 4, 2, 1.0}});
  const AssignmentResult result = RecordingAssigner().Solve({.candidates = candidates});
  EXPECT_EQ(result.stats.figures.Integer("calls"), 2);
  EXPECT_EQ(result.stats.figures.Real("candidates"), 3.0);
  EXPECT_EQ(result.stats.proven_optimal, false);
  const AssignmentResult whole = RecordingAssigner().Solve(
      {.candidates = CandidateSet(4, 2, {{0, 1, 0, 1.0}, {1, 2, 1, 1.0}})});
  EXPECT_EQ(whole.stats.figures.Integer("calls"), 1);
  EXPECT_EQ(whole.stats.proven_optimal, true);
}

TEST(AssignerFiguresTest, KeepsTheOrderFirstSetAndTheKind) {
  AssignerFigures figures;
  EXPECT_TRUE(figures.empty());
  figures.Set("nodes", 7);
  figures.Set("lp_seconds", 0.25);
  figures.Set("nodes", 9);  // replaced in its place
  figures.Add("lp_seconds", 0.5);
  figures.Add("cuts", 3);  // absent: set
  ASSERT_EQ(figures.figures().size(), 3u);
  EXPECT_EQ(figures.figures()[0].name, "nodes");
  EXPECT_EQ(figures.figures()[1].name, "lp_seconds");
  EXPECT_EQ(figures.figures()[2].name, "cuts");
  EXPECT_EQ(figures.Integer("nodes"), 9);
  EXPECT_EQ(figures.Real("lp_seconds"), 0.75);
  EXPECT_EQ(figures.Integer("cuts"), 3);
  // Each kind is read as itself only.
  EXPECT_FALSE(figures.Real("nodes").has_value());
  EXPECT_FALSE(figures.Integer("lp_seconds").has_value());
  EXPECT_FALSE(figures.Integer("absent").has_value());

  AssignerFigures more;
  more.Set("cuts", 2);
  more.Set("rounds", 1);
  figures.Add(more);
  EXPECT_EQ(figures.Integer("cuts"), 5);
  EXPECT_EQ(figures.Integer("rounds"), 1);
  EXPECT_EQ(figures.figures().back().name, "rounds");
}

TEST(AssignerFiguresTest, ANameThatIsNotSnakeCaseOrIsTakenIsABrokenInvariant) {
  AssignerFigures figures;
  for (const char* name : {"", "Nodes", "2nd", "lp-seconds", "with space"}) {
    EXPECT_THROW(figures.Set(name, 1), InvariantError) << name;
  }
  for (const char* name : {"status", "num_candidates", "gap", "upper_bound", "reassignments"}) {
    EXPECT_THROW(figures.Set(name, 1), InvariantError) << name;
  }
  figures.Set("nodes", 1);
  EXPECT_THROW(figures.Add("nodes", 0.5), InvariantError);  // a count plus a real
  EXPECT_EQ(figures.Integer("nodes"), 1);
}

TEST(AssignerFiguresTest, TheBriefReportListsThem) {
  const CandidateSet candidates(4, 2, {{0, 1, 0, 1.0}, {1, 2, 1, 1.0}});
  const std::string report = RecordingAssigner().Solve({.candidates = candidates}).BriefReport();
  EXPECT_NE(report.find(", proven optimal, calls 1, candidates 2"), std::string::npos) << report;
}

TEST(IsPackingTest, NamesTheFirstOffence) {
  const CandidateSet candidates = Candidates();
  std::string why;
  EXPECT_TRUE(IsPacking(candidates, std::vector<int>{0, 1, 3}, &why));
  EXPECT_FALSE(IsPacking(candidates, std::vector<int>{1, 2}, &why));  // share sensor 2
  EXPECT_EQ(why, "entry 1 conflicts with entry 0");
  EXPECT_FALSE(IsPacking(candidates, std::vector<int>{0, 0}, &why));
  EXPECT_FALSE(IsPacking(candidates, std::vector<int>{-1}, &why));
  EXPECT_EQ(why, "entry 0 is not a candidate");
}

TEST(ObjectiveTest, NamesRoundTrip) {
  for (Objective objective : {Objective::kMaxTracks, Objective::kMinError}) {
    EXPECT_EQ(ParseObjective(ObjectiveName(objective)), objective);
  }
  EXPECT_FALSE(ParseObjective("max_tracks").has_value());
}

}  // namespace
}  // namespace foa
