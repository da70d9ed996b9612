#include "foa/io/commands.h"

#include <gtest/gtest.h>

#include "scratch_directory.h"
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foa/error_metric.h"
#include "foa/input_error.h"
#include "foa/io/text_file.h"

namespace foa::io {
namespace {

namespace fs = std::filesystem;

// 1 / baseline: hand-computable errors.
class InverseBaselineMetric : public PairErrorMetric {
 public:
  double PairError(const Sensor& a, const Sensor& b, const TargetBelief&) const override {
    const double baseline = (a.position - b.position).norm();
    return baseline > 0 ? 1.0 / baseline : kInfiniteError;
  }
};

class UnitMetric : public PairErrorMetric {
 public:
  double PairError(const Sensor&, const Sensor&, const TargetBelief&) const override { return 1.0; }
};

// Keeps the warm start, then adds every candidate that fits, in id order.
class FirstFitAssigner : public Assigner {
 public:
  explicit FirstFitAssigner(AssignerTraits traits) : traits_(std::move(traits)) {}
  AssignerTraits traits() const override { return traits_; }

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem, AssignmentResult*) const override {
    std::vector<int> chosen = problem.initial;
    std::string why;
    for (int id = 0; id < problem.candidates.size(); ++id) {
      chosen.push_back(id);
      if (!IsPacking(problem.candidates, chosen, &why)) chosen.pop_back();
    }
    return chosen;
  }

 private:
  AssignerTraits traits_;
};

AssignerTraits Traits(bool max_tracks, bool min_error, bool needs_scene) {
  AssignerTraits traits;
  traits.supports_max_tracks = max_tracks;
  traits.supports_min_error = min_error;
  traits.needs_scene = needs_scene;
  traits.max_tracks_ratio = max_tracks ? std::optional<double>(3) : std::nullopt;
  traits.summary = "test summary";
  return traits;
}

class SolveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    metrics_.Register("inverse-baseline", "1 / baseline",
                      [] { return std::make_unique<InverseBaselineMetric>(); });
    metrics_.Register("unit", "always 1", [] { return std::make_unique<UnitMetric>(); });
    auto add = [this](const char* name, AssignerTraits traits) {
      assigners_.Register(name, std::string("test ") + name,
                          [traits] { return std::make_unique<FirstFitAssigner>(traits); });
    };
    add("first-fit", Traits(true, false, false));
    add("min-error-only", Traits(false, true, false));
    add("scene-only", Traits(true, false, true));

    options_.instance_path = kExplicit;
    options_.assigner = "first-fit";
  }

  std::string Write(const std::string& name, const std::string& text) const {
    const std::string path = scratch_.PathOf(name);
    WriteTextFileAtomically(path, text);
    return path;
  }

  // Five cameras and a wall at x = 2 from y = -1 to 5:
  //   0 (0, 0)   1 (0, 4)   4 (1, -3)   left of the wall, see target 0 at (1, 2)
  //   2 (4, 0)   3 (4, 4)               right of it, see target 1 at (3, 2)
  // Camera 4's line to target 1 meets the wall at (2, -0.5). Candidates and
  // their 1 / baseline errors:
  //   (0, 1) -> 0: 1/4 = 0.25   (0, 4) -> 0: 1/sqrt(10) = 0.316
  //   (1, 4) -> 0: 1/sqrt(50) = 0.141   (2, 3) -> 1: 1/4 = 0.25
  std::string Scene(const std::string& extra = "") const {
    return Write("scene.json", R"({
      "sensors": [{"kind": "bearing", "position": [0, 0]}, {"kind": "bearing", "position": [0, 4]},
                  {"kind": "bearing", "position": [4, 0]}, {"kind": "bearing", "position": [4, 4]},
                  {"kind": "bearing", "position": [1, -3]}],
      "targets": [{"position": [1, 2]}, {"position": [3, 2]}],
      "occluders": [{"segment": [[2, -1], [2, 5]]}])" +
                                   extra + "}");
  }

  SolveOutcome Run() const { return Solve(options_, metrics_, assigners_); }

  // Expects Solve() to throw InputError(source, location, ...fragment...).
  void ExpectError(const std::string& source, const std::string& location,
                   const std::string& fragment) const {
    try {
      Run();
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_EQ(error.source(), source);
      EXPECT_EQ(error.location(), location);
      EXPECT_NE(error.message().find(fragment), std::string::npos) << error.message();
    }
  }

  // tests/data/explicit_small.json: 4 sensors, 3 targets,
  //   id 0: (0, 1) -> 0, 1.0    id 1: (2, 3) -> 1, 1.5    id 2: (1, 2) -> 2, 0.25
  //   id 3: (0, 3) -> 2, 0.75   id 4: (1, 3) -> 0, 2.0
  static constexpr const char* kExplicit = FOA_TEST_DATA_DIR "/explicit_small.json";

  MetricRegistry metrics_;
  AssignerRegistry assigners_;
  SolveOptions options_;
  test_support::ScratchDirectory scratch_;
};

TEST_F(SolveTest, ExplicitInstance) {
  // First fit in id order: id 0, then id 1; ids 2, 3, 4 each meet one of them.
  const SolveOutcome outcome = Run();
  EXPECT_EQ(outcome.num_candidates, 5);
  EXPECT_EQ(outcome.result.track_ids, std::vector<int>({0, 1}));
  const nlohmann::json json = nlohmann::json::parse(outcome.json);
  EXPECT_EQ(json["assigner"], "first-fit");
  EXPECT_EQ(json["objective"], "max-tracks");
  EXPECT_EQ(json["num_tracks"], 2);
  EXPECT_EQ(json["total_error"], 2.5);
  EXPECT_EQ(json["untracked_targets"], nlohmann::json({2}));
  EXPECT_EQ(json["stats"]["num_candidates"], 5);
}

TEST_F(SolveTest, ThresholdPrunesExplicitTracks) {
  // Ids 1 (1.5) and 4 (2.0) go; ids 2 and 3 meet id 0.
  options_.threshold = 1.2;
  const SolveOutcome outcome = Run();
  EXPECT_EQ(outcome.num_candidates, 3);
  EXPECT_EQ(outcome.result.num_tracks, 1);
  EXPECT_EQ(outcome.result.total_error, 1.0);
}

TEST_F(SolveTest, WarmStartReachesTheAssigner) {
  // Starting from id 2 (sensors 1, 2), nothing else fits.
  options_.initial_path =
      Write("initial.json", R"({"tracks": [{"sensors": [2, 1], "target": 2}]})");
  const SolveOutcome outcome = Run();
  EXPECT_EQ(outcome.result.track_ids, std::vector<int>({2}));
}

TEST_F(SolveTest, OutputIsAcceptedAsTheNextWarmStart) {
  const SolveOutcome first = Run();
  options_.initial_path = Write("first.json", first.json);
  EXPECT_EQ(Run().result.track_ids, first.result.track_ids);
}

TEST_F(SolveTest, WarmStartMustBeCandidates) {
  // Id 1 is above the threshold, so no longer a candidate.
  options_.threshold = 1.2;
  options_.initial_path =
      Write("initial.json", R"({"tracks": [{"sensors": [2, 3], "target": 1}]})");
  ExpectError(options_.initial_path, "/tracks/0", "not a candidate");
}

TEST_F(SolveTest, SceneInstanceBuildsTheValidTracks) {
  options_.instance_path = Scene(R"(, "metric": "inverse-baseline")");
  const SolveOutcome outcome = Run();
  EXPECT_EQ(outcome.num_candidates, 4);
  // First fit: (0, 1) -> 0, then (2, 3) -> 1.
  EXPECT_EQ(outcome.result.num_tracks, 2);
  EXPECT_DOUBLE_EQ(outcome.result.total_error, 0.5);
}

TEST_F(SolveTest, SceneThresholdIsTheSmallerOfFileAndOption) {
  options_.instance_path = Scene(R"(, "metric": "inverse-baseline", "threshold": 0.3)");
  EXPECT_EQ(Run().num_candidates, 3);  // (0, 4) at 0.316 goes
  options_.threshold = 0.2;
  EXPECT_EQ(Run().num_candidates, 1);  // only (1, 4) at 0.141 stays
  options_.threshold = 5;
  EXPECT_EQ(Run().num_candidates, 3);  // the file's 0.3 still applies
}

TEST_F(SolveTest, MetricOptionOverridesTheScene) {
  // "unit" rates every pair 1.0, above the file's threshold.
  options_.instance_path = Scene(R"(, "metric": "inverse-baseline", "threshold": 0.3)");
  options_.metric = "unit";
  EXPECT_EQ(Run().num_candidates, 0);
}

TEST_F(SolveTest, SceneMetricDefaultsToPosteriorDeterminant) {
  // Not registered in this test's registry: the error shows the default.
  options_.instance_path = Scene();
  ExpectError(options_.instance_path, "/metric", "unknown metric 'posterior-det'");
}

TEST_F(SolveTest, UnknownMetricInTheFile) {
  options_.instance_path = Scene(R"(, "metric": "nope")");
  ExpectError(options_.instance_path, "/metric",
              "unknown metric 'nope' (known: inverse-baseline, unit)");
}

TEST_F(SolveTest, UnknownMetricOption) {
  options_.metric = "nope";
  ExpectError("command line", "--metric", "known: inverse-baseline, unit");
}

TEST_F(SolveTest, MetricOptionNeedsAScene) {
  options_.metric = "unit";
  ExpectError("command line", "--metric", "scene-form instances only");
}

TEST_F(SolveTest, UnknownAssigner) {
  options_.assigner = "best";
  ExpectError("command line", "--assigner",
              "unknown assigner 'best' (known: first-fit, min-error-only, scene-only)");
}

TEST_F(SolveTest, UnknownObjective) {
  options_.objective = "fastest";
  ExpectError("command line", "--objective", "known: max-tracks, min-error");
}

TEST_F(SolveTest, UnsupportedObjectiveNamesTheAssignersThatSupportIt) {
  options_.objective = "min-error";
  ExpectError("command line", "--objective",
              "assigner 'first-fit' does not support objective min-error (assigners that do: "
              "min-error-only)");
}

TEST_F(SolveTest, AssignerNeedingASceneRejectsExplicitInstances) {
  options_.assigner = "scene-only";
  ExpectError("command line", "--assigner", "needs a scene-form instance");
}

TEST_F(SolveTest, BadNumbers) {
  options_.threshold = -1;
  ExpectError("command line", "--threshold", "must be a number >= 0, got -1");
  options_.threshold = std::nan("");
  ExpectError("command line", "--threshold", "got nan");
  options_.threshold = 1;
  options_.time_limit_seconds = 0;
  ExpectError("command line", "--time-limit", "> 0");
  options_.time_limit_seconds = std::nan("");
  ExpectError("command line", "--time-limit", "> 0");
  options_.time_limit_seconds = 1;
  options_.num_threads = 0;
  ExpectError("command line", "--threads", "must be an integer in [1, 1024], got 0");
  options_.num_threads = 5000;
  ExpectError("command line", "--threads", "got 5000");
}

TEST_F(SolveTest, OptionsAreCheckedBeforeTheInstanceIsRead) {
  options_.instance_path = "no/such/file.json";
  options_.assigner = "best";
  ExpectError("command line", "--assigner", "unknown assigner");
  options_.assigner = "first-fit";
  ExpectError("no/such/file.json", "", "cannot open");
}

TEST_F(SolveTest, Listings) {
  const std::string assigners = ListAssigners(assigners_);
  for (const char* expected :
       {"first-fit\n", "min-error-only\n", "scene-only\n", "    test first-fit\n",
        "objectives: max-tracks\n", "objectives: min-error\n", "exact: no\n",
        "proven ratio: max-tracks: OPT count / ours <= 3\n", "proven ratio: none\n",
        "needs a scene: yes\n", "    test summary\n"}) {
    EXPECT_NE(assigners.find(expected), std::string::npos) << expected << " in\n" << assigners;
  }
  EXPECT_EQ(ListMetrics(metrics_), "inverse-baseline\n    1 / baseline\nunit\n    always 1\n");
}

TEST(OneLineTest, EscapesLineBreaks) {
  EXPECT_EQ(OneLine("a\nb\tc\x01"), "a\\nb\\tc\\u0001");
  const std::string long_line(500, 'x');
  EXPECT_EQ(OneLine(long_line), long_line);  // never shortened
}

}  // namespace
}  // namespace foa::io
