#include "foa/io/assignment_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foa/input_error.h"
#include "heap_meter.h"

namespace foa::io {
namespace {

// Answers with a preset packing and preset stats, so the figures that
// Assigner::Solve() derives (counts, errors, untracked targets) are known.
class FixedAssigner : public Assigner {
 public:
  FixedAssigner(std::vector<int> ids, AssignerStats stats, std::string message = "")
      : ids_(std::move(ids)), stats_(stats), message_(std::move(message)) {}

  AssignerTraits traits() const override {
    AssignerTraits traits;
    traits.supports_max_tracks = true;
    return traits;
  }

 protected:
  std::vector<int> Assign(const AssignmentProblem&, AssignmentResult* result) const override {
    result->stats = stats_;
    result->message = message_;
    return ids_;
  }

 private:
  std::vector<int> ids_;
  AssignerStats stats_;
  std::string message_;
};

// 6 sensors, 3 targets:
//   id 0: (0, 1) -> 0, 0.5     id 1: (2, 3) -> 1, 1.25    id 2: (1, 4) -> 2, 2.0
//   id 3: (4, 5) -> 0, 0.75    id 4: (4, 5) -> 2, 3.0
CandidateSet Candidates() {
  return CandidateSet(
      6, 3, {{0, 1, 0, 0.5}, {2, 3, 1, 1.25}, {1, 4, 2, 2.0}, {4, 5, 0, 0.75}, {4, 5, 2, 3.0}});
}

AssignmentResult SolveWith(const CandidateSet& candidates, std::vector<int> ids,
                           AssignerStats stats = {}) {
  return FixedAssigner(std::move(ids), stats).Solve(AssignmentProblem{.candidates = candidates});
}

void ExpectError(const std::string& text, const std::string& pointer, const std::string& fragment) {
  SCOPED_TRACE(text);
  const CandidateSet candidates = Candidates();
  try {
    ParseAssignment(text, "initial.json", candidates);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "initial.json");
    EXPECT_EQ(error.location(), pointer);
    EXPECT_NE(error.message().find(fragment), std::string::npos) << error.message();
  }
}

TEST(FormatAssignmentTest, WritesEveryField) {
  const CandidateSet candidates = Candidates();
  AssignerStats stats;
  stats.figures.Set("improving_swaps", 3);
  stats.figures.Set("passes", 2);
  const AssignmentResult result = SolveWith(candidates, {3, 1}, stats);
  const nlohmann::json json =
      nlohmann::json::parse(FormatAssignment(result, candidates, "2-local", Objective::kMaxTracks));

  EXPECT_EQ(json["assigner"], "2-local");
  EXPECT_EQ(json["objective"], "max-tracks");
  // Ordered by target: id 3 (target 0), then id 1 (target 1).
  ASSERT_EQ(json["tracks"].size(), 2u);
  EXPECT_EQ(json["tracks"][0]["sensors"], nlohmann::json({4, 5}));
  EXPECT_EQ(json["tracks"][0]["target"], 0);
  EXPECT_EQ(json["tracks"][0]["error"], 0.75);
  EXPECT_EQ(json["tracks"][1]["sensors"], nlohmann::json({2, 3}));
  EXPECT_EQ(json["num_tracks"], 2);
  EXPECT_EQ(json["total_error"], 2.0);  // 0.75 + 1.25
  EXPECT_EQ(json["max_error"], 1.25);
  EXPECT_EQ(json["untracked_targets"], nlohmann::json({2}));
  EXPECT_TRUE(json["seconds"].is_number());
  EXPECT_GE(json["seconds"].get<double>(), 0.0);
  const nlohmann::json& written_stats = json["stats"];
  EXPECT_EQ(written_stats["status"], "solved");
  EXPECT_EQ(written_stats["num_candidates"], 5);
  EXPECT_EQ(written_stats["improving_swaps"], 3);
  EXPECT_EQ(written_stats["passes"], 2);
  // Absent stats are left out rather than written as null.
  EXPECT_FALSE(written_stats.contains("proven_optimal"));
  EXPECT_FALSE(written_stats.contains("nodes"));
  EXPECT_FALSE(written_stats.contains("message"));
}

TEST(FormatAssignmentTest, ExactStatsAndMessage) {
  const CandidateSet candidates = Candidates();
  AssignerStats stats;
  stats.proven_optimal = false;
  stats.figures.Set("nodes", 1234);
  const AssignmentResult result = FixedAssigner({0}, stats, "time limit \"1 s\" reached")
                                      .Solve(AssignmentProblem{.candidates = candidates});
  const nlohmann::json json =
      nlohmann::json::parse(FormatAssignment(result, candidates, "exact", Objective::kMinError));
  EXPECT_EQ(json["objective"], "min-error");
  EXPECT_EQ(json["stats"]["proven_optimal"], false);
  EXPECT_EQ(json["stats"]["nodes"], 1234);
  // Quotes in the message are escaped, so the file stays valid JSON.
  EXPECT_EQ(json["stats"]["message"], "time limit \"1 s\" reached");
}

// docs/formats.md lists the stats members in this order, whether foa or the
// assigner reports them; an assigner's own figures follow in the order it
// set them, counts as integers, real quantities as numbers.
TEST(FormatAssignmentTest, StatsComeInTheDocumentedOrderThenTheAssignersOwnFigures) {
  const CandidateSet candidates = Candidates();
  AssignmentResult result;
  result.status = SolveStatus::kTimeLimitReached;
  result.message = "stopped";
  AssignerStats& stats = result.stats;
  stats.figures.Set("own_real", 0.5);
  stats.figures.Set("iterations", 4);
  stats.figures.Set("nodes", 3);
  stats.figures.Set("own_count", 7);
  stats.figures.Set("passes", 2);
  stats.figures.Set("improving_swaps", 1);
  stats.penalized_error = 2.5;
  stats.reassignments = 0;
  stats.largest_component = 3;
  stats.components = 1;
  stats.gap = 0.25;
  stats.lower_bound = 1.5;
  stats.upper_bound = 3;
  stats.proven_optimal = false;
  const std::string text = FormatAssignment(result, candidates, "mine", Objective::kMinError);
  const std::string expected = R"(  "stats": {
    "status": "time-limit-reached",
    "message": "stopped",
    "num_candidates": 5,
    "improving_swaps": 1,
    "passes": 2,
    "proven_optimal": false,
    "nodes": 3,
    "upper_bound": 3,
    "lower_bound": 1.5,
    "gap": 0.25,
    "iterations": 4,
    "components": 1,
    "largest_component": 3,
    "reassignments": 0,
    "penalized_error": 2.5,
    "own_real": 0.5,
    "own_count": 7
  }
}
)";
  ASSERT_GE(text.size(), expected.size());
  EXPECT_EQ(text.substr(text.size() - expected.size()), expected) << text;
}

TEST(FormatAssignmentTest, EmptyAssignment) {
  const CandidateSet candidates = Candidates();
  const std::string text =
      FormatAssignment(SolveWith(candidates, {}), candidates, "greedy", Objective::kMaxTracks);
  const nlohmann::json json = nlohmann::json::parse(text);
  EXPECT_TRUE(json["tracks"].is_array());
  EXPECT_TRUE(json["tracks"].empty());
  EXPECT_EQ(json["max_error"], 0.0);
  EXPECT_EQ(json["untracked_targets"], nlohmann::json({0, 1, 2}));
}

// A million untracked targets make 7.9 MB of text ("0, 1, ..., 999999").
// Built with strings that grow by doubling, the answer once held four
// times that at its peak; made in one piece, twice (the list, then the text
// it goes into).
TEST(FormatAssignmentTest, AMillionUntrackedTargetsTakeTwiceTheirTextAtMost) {
  const CandidateSet candidates(2, 1'000'000, {});
  const AssignmentResult result = SolveWith(candidates, {});
  const test_support::HeapMeter meter;
  const std::string text = FormatAssignment(result, candidates, "greedy", Objective::kMaxTracks);
  EXPECT_GT(text.size(), 7'888'890u);
  EXPECT_LE(meter.PeakBytes(), 2 * text.size() + (64 << 10)) << text.size();
}

TEST(FormatAssignmentTest, ErrorsRoundTripExactly) {
  // 0.1 and 1/3 have no short decimal form; the text must still read back
  // as the same doubles.
  const CandidateSet candidates(2, 1, {{0, 1, 0, 1.0 / 3.0}});
  const nlohmann::json json = nlohmann::json::parse(
      FormatAssignment(SolveWith(candidates, {0}), candidates, "greedy", Objective::kMaxTracks));
  EXPECT_EQ(json["tracks"][0]["error"].get<double>(), 1.0 / 3.0);
}

TEST(FormatAssignmentTest, TheLargestErrorsSumToAFiniteTotal) {
  // Errors are at most kMaxTrackError = 1e300, so even two of them (or 10^7)
  // sum to a finite number, which JSON can hold.
  const CandidateSet candidates(4, 2, {{0, 1, 0, kMaxTrackError}, {2, 3, 1, kMaxTrackError}});
  const nlohmann::json json = nlohmann::json::parse(
      FormatAssignment(SolveWith(candidates, {0, 1}), candidates, "greedy", Objective::kMaxTracks));
  EXPECT_EQ(json["total_error"], 2e300);
  EXPECT_EQ(json["max_error"], 1e300);
}

TEST(ParseAssignmentTest, RoundTrip) {
  const CandidateSet candidates = Candidates();
  const AssignmentResult result = SolveWith(candidates, {4, 1, 0});
  ASSERT_EQ(result.track_ids, std::vector<int>({0, 1, 4}));  // ordered by target
  const std::string text = FormatAssignment(result, candidates, "2-local", Objective::kMaxTracks);
  EXPECT_EQ(ParseAssignment(text, "out.json", candidates), result.track_ids);
}

TEST(ParseAssignmentTest, AcceptsAMinimalHandWrittenFile) {
  const CandidateSet candidates = Candidates();
  // Sensors in either order; the error is not needed, and a stale one is
  // ignored.
  EXPECT_EQ(ParseAssignment(R"({"tracks": [{"sensors": [3, 2], "target": 1, "error": 99},
                                           {"sensors": [0, 1], "target": 0}]})",
                            "x", candidates),
            std::vector<int>({1, 0}));
  EXPECT_TRUE(ParseAssignment(R"({"tracks": []})", "x", candidates).empty());
}

TEST(ParseAssignmentErrorTest, NotACandidate) {
  ExpectError(R"({"tracks": [{"sensors": [0, 1], "target": 0},
                             {"sensors": [2, 4], "target": 1}]})",
              "/tracks/1", "sensors 2 and 4 with target 1 is not a candidate");
  ExpectError(R"({"tracks": [{"sensors": [0, 1], "target": 7}]})", "/tracks/0", "not a candidate");
  ExpectError(R"({"tracks": [{"sensors": [0, 1e12], "target": 0}]})", "/tracks/0",
              "not a candidate");
}

TEST(ParseAssignmentErrorTest, Conflicting) {
  // Ids 0 (0, 1) -> 0 and 2 (1, 4) -> 2 share sensor 1.
  ExpectError(R"({"tracks": [{"sensors": [0, 1], "target": 0},
                             {"sensors": [1, 4], "target": 2}]})",
              "/tracks/1", "uses sensor 1, as /tracks/0 does");
  // Ids 0 and 3 share target 0.
  ExpectError(R"({"tracks": [{"sensors": [0, 1], "target": 0},
                             {"sensors": [4, 5], "target": 0}]})",
              "/tracks/1", "uses target 0, as /tracks/0 does");
  // Listing one track twice is a conflict too.
  ExpectError(R"({"tracks": [{"sensors": [2, 3], "target": 1},
                             {"sensors": [3, 2], "target": 1}]})",
              "/tracks/1", "uses sensor");
}

TEST(ParseAssignmentErrorTest, Shape) {
  ExpectError("[]", "", "an assignment must be a JSON object, got an array");
  ExpectError(R"({"num_tracks": 0})", "/tracks", "required field is missing");
  ExpectError(R"({"tracks": {}})", "/tracks", "must be an array");
  ExpectError(R"({"tracks": [[0, 1, 0]]})", "/tracks/0", "must be a track {\"sensors\"");
  ExpectError(R"({"tracks": [{"sensors": [0, 1]}]})", "/tracks/0/target",
              "required field is missing");
  ExpectError(R"({"tracks": [{"sensors": [0], "target": 0}]})", "/tracks/0/sensors",
              "must be a sensor pair [a, b]");
  ExpectError(R"({"tracks": [{"sensors": [0, 1.5], "target": 0}]})", "/tracks/0/sensors/1",
              "fraction");
  ExpectError(R"({"tracks": [{"sensors": [0, 1], "target": -1}]})", "/tracks/0/target",
              "non-negative");
  ExpectError(R"({"tracks": [{"sensors": [0, 1], "target": 0})", "/tracks/1", "truncated JSON");
}

}  // namespace
}  // namespace foa::io
