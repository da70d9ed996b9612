// End-to-end tests of the `foa` command line: exit codes, the one-line
// error contract, the output JSON, atomic --out and the --initial round trip.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foa/plugins/builtins.h"
#include "foa_cli_fixture.h"

namespace {

using foa::cli_testing::FoaTest;
using foa::cli_testing::Outcome;
using foa::cli_testing::ReadAll;

const std::string kData = FOA_TEST_DATA_DIR;
const std::string kExplicit = kData + "/explicit_small.json";
const std::string kScene = kData + "/scene_small.json";

std::vector<std::string> Registered(bool assigners) {
  foa::MetricRegistry metrics;
  foa::AssignerRegistry assigner_registry;
  foa::plugins::RegisterBuiltins(metrics, assigner_registry);
  return assigners ? assigner_registry.names() : metrics.names();
}

void ExpectContract(const nlohmann::json& json) {
  for (const char* field : {"assigner", "objective", "tracks", "num_tracks", "total_error",
                            "max_error", "untracked_targets", "seconds", "stats"}) {
    EXPECT_TRUE(json.contains(field)) << field;
  }
  EXPECT_TRUE(json["stats"].contains("status"));
  EXPECT_TRUE(json["stats"].contains("num_candidates"));
  EXPECT_EQ(json["num_tracks"], json["tracks"].size());
}

TEST_F(FoaTest, HelpDocumentsEveryCommandAndFlag) {
  const Outcome top = Run({"--help"});
  EXPECT_EQ(top.exit_code, 0);
  for (const char* text : {"solve", "assigners", "metrics", "--log-level", "Exit status"}) {
    EXPECT_NE(top.out.find(text), std::string::npos) << text;
  }
  const Outcome solve = Run({"solve", "--help"});
  EXPECT_EQ(solve.exit_code, 0);
  for (const char* text :
       {"INSTANCE", "--assigner", "--objective", "--initial", "--threshold", "--time-limit",
        "--threads", "--out", "--metric", "--bound", "--gap", "--iterations", "--swap-size",
        "--param", "--switch-cost", "max-tracks", "min-error", "num_sensors", "sensors"}) {
    EXPECT_NE(solve.out.find(text), std::string::npos) << text;
  }
  for (const std::string& name : Registered(/*assigners=*/true)) {
    EXPECT_NE(solve.out.find(name), std::string::npos) << name;
  }
}

TEST_F(FoaTest, NoCommandIsAnError) {
  const Outcome outcome = Run({});
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_TRUE(outcome.OneErrorLine()) << outcome.err;
}

TEST_F(FoaTest, AssignersListsEveryRegisteredNameWithTraits) {
  const Outcome outcome = Run({"assigners"});
  EXPECT_EQ(outcome.exit_code, 0);
  for (const std::string& name : Registered(/*assigners=*/true)) {
    EXPECT_NE(outcome.out.find(name + "\n"), std::string::npos) << name;
  }
  for (const char* text : {"objectives: ", "exact: yes", "exact: no", "proven ratio: "}) {
    EXPECT_NE(outcome.out.find(text), std::string::npos) << text;
  }
}

TEST_F(FoaTest, MetricsListsEveryRegisteredName) {
  const Outcome outcome = Run({"metrics"});
  EXPECT_EQ(outcome.exit_code, 0);
  for (const std::string& name : Registered(/*assigners=*/false)) {
    EXPECT_NE(outcome.out.find(name + "\n"), std::string::npos) << name;
  }
}

// explicit_small.json: greedy by ascending error takes (1, 2) -> 2 at 0.25,
// which meets every other track; the unique 2-track packing is
// (0, 1) -> 0 at 1.0 and (2, 3) -> 1 at 1.5, so total 2.5, max 1.5.
TEST_F(FoaTest, SolvesTheExplicitFixtureWithEveryAssigner) {
  const Outcome greedy = Run({"solve", kExplicit, "--assigner", "greedy"});
  ASSERT_EQ(greedy.exit_code, 0) << greedy.err;
  EXPECT_TRUE(greedy.err.empty()) << greedy.err;
  ExpectContract(greedy.Json());
  EXPECT_EQ(greedy.Json()["num_tracks"], 1);
  EXPECT_EQ(greedy.Json()["untracked_targets"], nlohmann::json({0, 1}));

  for (const char* assigner : {"2-local", "3-local", "exact"}) {
    const Outcome outcome = Run({"solve", kExplicit, "--assigner", assigner});
    ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
    const nlohmann::json json = outcome.Json();
    ExpectContract(json);
    EXPECT_EQ(json["assigner"], assigner);
    EXPECT_EQ(json["objective"], "max-tracks");
    EXPECT_EQ(json["num_tracks"], 2);
    EXPECT_EQ(json["total_error"], 2.5);
    EXPECT_EQ(json["max_error"], 1.5);
    EXPECT_EQ(json["untracked_targets"], nlohmann::json({2}));
    EXPECT_EQ(json["tracks"][0]["sensors"], nlohmann::json({0, 1}));
    EXPECT_EQ(json["tracks"][1]["sensors"], nlohmann::json({2, 3}));
    EXPECT_EQ(json["stats"]["num_candidates"], 5);
  }
}

TEST_F(FoaTest, LagrangianAndBoundReportProvenBounds) {
  // The fixture's optimum, 2 tracks of total error 2.5: 4 sensors hold at
  // most 2 tracks, so every certified answer of 2 tracks has count gap 0.
  const Outcome lagrangian =
      Run({"solve", kExplicit, "--assigner", "lagrangian", "--objective", "min-error"});
  ASSERT_EQ(lagrangian.exit_code, 0) << lagrangian.err;
  const nlohmann::json answer = lagrangian.Json();
  ExpectContract(answer);
  EXPECT_EQ(answer["num_tracks"], 2);
  EXPECT_EQ(answer["total_error"], 2.5);
  EXPECT_EQ(answer["stats"]["upper_bound"], 2);
  EXPECT_LE(answer["stats"]["lower_bound"].get<double>(), 2.5);
  EXPECT_GE(answer["stats"]["gap"].get<double>(), 0.0);
  EXPECT_EQ(answer["stats"]["components"], 1);

  // --bound on greedy, which takes 1 of the 2: the count gap is 1/2.
  const Outcome greedy = Run({"solve", kExplicit, "--assigner", "greedy", "--bound"});
  ASSERT_EQ(greedy.exit_code, 0) << greedy.err;
  EXPECT_EQ(greedy.Json()["num_tracks"], 1);
  EXPECT_EQ(greedy.Json()["stats"]["upper_bound"], 2);
  EXPECT_EQ(greedy.Json()["stats"]["gap"], 0.5);
  EXPECT_FALSE(greedy.Json()["stats"].contains("lower_bound"));  // max-tracks

  // --gap and --iterations belong to lagrangian; bad values are one line.
  const Outcome refused = Run({"solve", kExplicit, "--assigner", "greedy", "--gap", "0.01"});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--gap"), std::string::npos) << refused.err;
  const Outcome bad = Run({"solve", kExplicit, "--assigner", "lagrangian", "--gap", "1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("gap must be in [0, 1)"), std::string::npos) << bad.err;
}

TEST_F(FoaTest, DefaultsAre2LocalAndMaxTracks) {
  const nlohmann::json json = Run({"solve", kExplicit}).Json();
  EXPECT_EQ(json["assigner"], "2-local");
  EXPECT_EQ(json["objective"], "max-tracks");
}

TEST_F(FoaTest, MinErrorWithExact) {
  const Outcome outcome = Run({"solve", kExplicit, "--assigner", "exact", "--objective",
                               "min-error", "--time-limit", "30"});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(outcome.Json()["objective"], "min-error");
  EXPECT_EQ(outcome.Json()["total_error"], 2.5);
  EXPECT_EQ(outcome.Json()["stats"]["proven_optimal"], true);
}

TEST_F(FoaTest, ThresholdPrunesExplicitTracks) {
  // Tracks at 1.5 and 2.0 go; of the rest, (0, 1) -> 0 meets both others.
  const Outcome outcome = Run({"solve", kExplicit, "--threshold", "1.2"});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(outcome.Json()["stats"]["num_candidates"], 3);
  EXPECT_EQ(outcome.Json()["num_tracks"], 1);
  EXPECT_EQ(outcome.Json()["threshold"], 1.2);
  EXPECT_FALSE(outcome.Json().contains("metric")) << "an explicit instance lists its errors";
  EXPECT_FALSE(Run({"solve", kExplicit}).Json().contains("threshold"));
}

TEST_F(FoaTest, SolvesTheSceneFixture) {
  const Outcome outcome = Run({"solve", kScene, "--threads", "2"});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const nlohmann::json json = outcome.Json();
  ExpectContract(json);
  EXPECT_EQ(json["stats"]["num_candidates"], 4);
  EXPECT_EQ(json["num_tracks"], 2);
  EXPECT_TRUE(json["untracked_targets"].empty());
  // Target 1 is seen by cameras 2 and 3 only.
  EXPECT_EQ(json["tracks"][1]["sensors"], nlohmann::json({2, 3}));
  // The metric that rated the candidates, and delta_0: the smaller of the
  // file's and --threshold.
  EXPECT_EQ(json["metric"], "posterior-det");
  EXPECT_TRUE(json["threshold"].is_null()) << "no threshold anywhere: +inf, written as null";
  const nlohmann::json pruned =
      Run({"solve", kScene, "--threshold", "100", "--metric", "bearing-gdop"}).Json();
  EXPECT_EQ(pruned["metric"], "bearing-gdop");
  EXPECT_EQ(pruned["threshold"], 100.0);
}

TEST_F(FoaTest, BadFixturesNameFileAndPointer) {
  ExpectBadInput({"solve", kData + "/bad_track_index.json"}, kData + "/bad_track_index.json",
                 "/tracks/1/1", "sensor index 3 out of range [0, 3)");
  ExpectBadInput({"solve", kData + "/bad_scene_sigma.json"}, kData + "/bad_scene_sigma.json",
                 "/sensors/1/sigma", "> 0");
  ExpectBadInput({"solve", kData + "/bad_truncated.json"}, kData + "/bad_truncated.json",
                 "/tracks/1/2", "truncated JSON at byte");
}

TEST_F(FoaTest, HostileInputsFailCleanly) {
  ExpectBadInput({"solve", Write("deep.json", std::string(1'000'000, '['))}, PathOf("deep.json"),
                 "/0/0/0", "nesting deeper than 64 levels");
  ExpectBadInput({"solve", Write("huge.json", R"({"num_sensors": 1000000000000000, "num_targets": 1,
                                        "tracks": []})")},
                 PathOf("huge.json"), "/num_sensors", "exceeds the limit");
  ExpectBadInput({"solve", Write("array.json", "[1, 2]")}, PathOf("array.json"), "",
                 "must be a JSON object");
  ExpectBadInput({"solve", Write("binary.json", std::string("\x00\xff\n{", 4))},
                 PathOf("binary.json"), "", "not valid JSON at byte 0: a NUL character");
}

TEST_F(FoaTest, UnreadablePath) {
  ExpectBadInput({"solve", PathOf("absent.json")}, PathOf("absent.json"), "", "cannot open");
}

TEST_F(FoaTest, UnknownNamesListTheKnownOnes) {
  std::string known;
  for (const std::string& name : Registered(/*assigners=*/true)) {
    known += (known.empty() ? "" : ", ") + name;
  }
  ExpectBadInput({"solve", kExplicit, "--assigner", "best"}, "command line", "--assigner",
                 "unknown assigner 'best' (known: " + known + ")");
  ExpectBadInput({"solve", kExplicit, "--objective", "fast"}, "command line", "--objective",
                 "known: max-tracks, min-error");
  ExpectBadInput({"solve", kScene, "--metric", "nope"}, "command line", "--metric",
                 "known: bearing-gdop");
  // 2-local, the default assigner, is max-tracks only; exact and greedy
  // are among those that support min-error.
  ExpectBadInput({"solve", kExplicit, "--objective", "min-error"}, "command line", "--objective",
                 "assigner '2-local' does not support objective min-error (assigners that do: ");
  const Outcome run = Run({"solve", kExplicit, "--objective", "min-error"});
  EXPECT_NE(run.err.find("exact"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("greedy"), std::string::npos) << run.err;
  ExpectBadInput({"solve", kExplicit, "--metric", "posterior-det"}, "command line", "--metric",
                 "scene-form instances only");
}

TEST_F(FoaTest, BadNumericOptionsNameTheOption) {
  ExpectBadInput({"solve", kExplicit, "--threshold", "-1"}, "command line", "--threshold", ">= 0");
  ExpectBadInput({"solve", kExplicit, "--threshold", "nan"}, "command line", "--threshold", ">= 0");
  ExpectBadInput({"solve", kExplicit, "--threshold", "abc"}, "command line", "--threshold",
                 "must be a number");
  ExpectBadInput({"solve", kExplicit, "--time-limit", "0"}, "command line", "--time-limit", "> 0");
  ExpectBadInput({"solve", kExplicit, "--time-limit", "-5"}, "command line", "--time-limit", "> 0");
  ExpectBadInput({"solve", kExplicit, "--threads", "0"}, "command line", "--threads", "[1, 1024]");
  ExpectBadInput({"solve", kExplicit, "--threads", "two"}, "command line", "--threads",
                 "must be an integer");
  ExpectBadInput({"solve", kExplicit, "--log-level", "loud"}, "command line", "--log-level",
                 "unknown level");
  ExpectBadInput({"solve", kExplicit, "--frobnicate"}, "command line", "", "--frobnicate");
}

TEST_F(FoaTest, LogLevelGoesToStderrOnly) {
  const Outcome outcome = Run({"--log-level", "info", "solve", kExplicit});
  ASSERT_EQ(outcome.exit_code, 0);
  EXPECT_NE(outcome.err.find("candidate tracks"), std::string::npos) << outcome.err;
  EXPECT_NO_THROW(outcome.Json());
}

TEST_F(FoaTest, OutWritesTheFileAndNothingElse) {
  const Outcome outcome = Run({"solve", kExplicit, "--out", PathOf("result.json")});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_TRUE(outcome.out.empty());
  EXPECT_EQ(Entries(), std::vector<std::string>({"result.json"}));
  EXPECT_EQ(nlohmann::json::parse(ReadAll(PathOf("result.json")))["num_tracks"], 2);
}

TEST_F(FoaTest, OutIsUntouchedOnFailure) {
  const std::string previous = Write("result.json", "previous contents\n");
  for (const std::vector<std::string>& arguments :
       {std::vector<std::string>{"solve", kData + "/bad_track_index.json", "--out", previous},
        std::vector<std::string>{"solve", kExplicit, "--threshold", "-1", "--out", previous},
        std::vector<std::string>{"solve", kExplicit, "--initial", kData + "/bad_truncated.json",
                                 "--out", previous}}) {
    const Outcome outcome = Run(arguments);
    EXPECT_EQ(outcome.exit_code, 2);
    EXPECT_TRUE(outcome.OneErrorLine()) << outcome.err;
  }
  EXPECT_EQ(ReadAll(previous), "previous contents\n");
  EXPECT_EQ(Entries(), std::vector<std::string>({"result.json"}));  // no temporary left
}

// /dev/zero would be read until memory ran out (std::bad_alloc, exit 1), a
// FIFO would wait for a writer: every input is a regular file, and at most
// --max-input-bytes long.
TEST_F(FoaTest, InputsAreRegularFilesWithinTheSizeLimit) {
  const std::string out = PathOf("result.json");
  ExpectBadInput({"solve", "/dev/zero", "--out", out}, "/dev/zero", "",
                 "cannot read: not a regular file");
  const std::string fifo = PathOf("instance.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectBadInput({"solve", fifo, "--out", out}, fifo, "", "cannot read: not a regular file");
  ExpectBadInput({"solve", kExplicit, "--initial", fifo, "--out", out}, fifo, "",
                 "cannot read: not a regular file");
  const std::string size = std::to_string(std::filesystem::file_size(kExplicit));
  const std::string one_less = std::to_string(std::filesystem::file_size(kExplicit) - 1);
  ExpectBadInput({"--max-input-bytes", one_less, "solve", kExplicit, "--out", out}, kExplicit, "",
                 "cannot read: " + size + " bytes, more than the limit of " + one_less +
                     " (--max-input-bytes raises it)");
  EXPECT_EQ(Run({"solve", kExplicit, "--max-input-bytes", size}).exit_code, 0);
  ExpectBadInput({"--max-input-bytes", "1e9", "solve", kExplicit}, "command line",
                 "--max-input-bytes", "must be a number of bytes");
  EXPECT_EQ(Entries(), std::vector<std::string>({"instance.json"}));  // no result.json
}

TEST_F(FoaTest, OutIntoAMissingDirectoryNamesThePath) {
  const std::string path = PathOf("missing/result.json");
  ExpectBadInput({"solve", kExplicit, "--out", path}, path, "", "cannot create a temporary file");
  EXPECT_TRUE(Entries().empty());
}

TEST_F(FoaTest, OutputIsAcceptedAsInitial) {
  // Greedy's one track, then 2-local from it: the 1-out-2-in swap reaches 2.
  ASSERT_EQ(
      Run({"solve", kExplicit, "--assigner", "greedy", "--out", PathOf("greedy.json")}).exit_code,
      0);
  const Outcome outcome = Run({"solve", kExplicit, "--initial", PathOf("greedy.json")});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(outcome.Json()["num_tracks"], 2);
  EXPECT_EQ(outcome.Json()["stats"]["improving_swaps"], 1);
  // And that answer again, now already 2-locally optimal.
  const std::string second = Write("second.json", outcome.out);
  const Outcome again = Run({"solve", kExplicit, "--initial", second});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.Json()["tracks"], outcome.Json()["tracks"]);
  EXPECT_EQ(again.Json()["stats"]["improving_swaps"], 0);
}

TEST_F(FoaTest, SwitchCostKeepsThePreviousPairUnlessASwitchGainsMore) {
  // One target: its previous pair {0, 1} rates 1.0, the pair {2, 3} 0.6.
  const std::string instance = Write("one_target.json", R"({"num_sensors": 4, "num_targets": 1,
      "tracks": [[0, 1, 0, 1.0], [2, 3, 0, 0.6]]})");
  const std::string previous =
      Write("previous.json", R"({"tracks": [{"sensors": [0, 1], "target": 0}]})");
  const auto solve = [&](const std::string& switch_cost) {
    const Outcome outcome = Run({"solve", instance, "--assigner", "exact", "--objective",
                                 "min-error", "--initial", previous, "--switch-cost", switch_cost});
    EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
    return outcome.Json();
  };
  const nlohmann::json kept = solve("0.5");  // 1.0 against 0.6 + 0.5
  EXPECT_EQ(kept["total_error"], 1.0);
  EXPECT_EQ(kept["stats"]["reassignments"], 0);
  EXPECT_EQ(kept["stats"]["penalized_error"], 1.0);
  const nlohmann::json switched = solve("0.3");  // 1.0 against 0.6 + 0.3
  EXPECT_EQ(switched["total_error"], 0.6);
  EXPECT_EQ(switched["stats"]["reassignments"], 1);
  EXPECT_DOUBLE_EQ(switched["stats"]["penalized_error"].get<double>(), 0.9);

  ExpectBadInput({"solve", instance, "--switch-cost", "0.5"}, "command line", "--switch-cost",
                 "needs --initial");
  ExpectBadInput({"solve", instance, "--initial", previous, "--switch-cost", "-1"}, "command line",
                 "--switch-cost", "[0, 1e300]");
  ExpectBadInput({"solve", instance, "--initial", previous, "--switch-cost", "nan"}, "command line",
                 "--switch-cost", "[0, 1e300]");
  ExpectBadInput({"solve", instance, "--assigner", "line-2approx", "--objective", "min-error",
                  "--initial", previous, "--switch-cost", "1"},
                 "command line", "--switch-cost", "reads the scene");
}

TEST_F(FoaTest, BadInitialAssignments) {
  const std::string conflicting = Write("conflicting.json", R"({"tracks": [
      {"sensors": [0, 1], "target": 0}, {"sensors": [1, 2], "target": 2}]})");
  ExpectBadInput({"solve", kExplicit, "--initial", conflicting}, conflicting, "/tracks/1",
                 "uses sensor 1, as /tracks/0 does");
  const std::string stranger = Write("stranger.json", R"({"tracks": [
      {"sensors": [0, 2], "target": 0}]})");
  ExpectBadInput({"solve", kExplicit, "--initial", stranger}, stranger, "/tracks/0",
                 "not a candidate");
}

}  // namespace

namespace foa::cli_testing {
namespace {

TEST_F(FoaTest, AFailedPreconditionIsABadInputNamingIt) {
  // Camera 3 is 0.31 m off y = 0, where cameras 0, 1 and 2 lie: the line
  // through two of those holds three cameras, so camera 3 is named.
  const std::string scene = Write("scene.json", R"({
    "sensors": [{"kind": "bearing", "position": [0, 0]}, {"kind": "bearing", "position": [1, 0]},
                {"kind": "bearing", "position": [2, 0]}, {"kind": "bearing", "position": [3, 0.31]}],
    "targets": [{"position": [1, 5]}, {"position": [2, 6]}],
    "metric": "stereo-z-over-b"})");
  const Outcome run =
      Run({"solve", scene, "--assigner", "line-2approx", "--objective", "min-error"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(run.OneErrorLine()) << run.err;
  EXPECT_NE(run.err.find("scene.json: line-2approx needs collinear cameras: sensor 3 is 0.31 m "
                         "off the line through sensors 0 and 2"),
            std::string::npos)
      << run.err;
  EXPECT_TRUE(run.out.empty());
}

TEST_F(FoaTest, EpsilonReachesLinePtasAndNoOtherAssigner) {
  // Four equidistant cameras, two targets at depths 2 and 1 over the middle:
  // with epsilon = 1/4 (16 blocks, more than the 2 pairs) the PTAS is exact.
  const std::string scene = Write("line.json", R"({
    "sensors": [{"kind": "bearing", "position": [0, 0]}, {"kind": "bearing", "position": [1, 0]},
                {"kind": "bearing", "position": [2, 0]}, {"kind": "bearing", "position": [3, 0]}],
    "targets": [{"position": [1.5, 2]}, {"position": [1.5, 1]}],
    "metric": "stereo-z-over-b"})");
  const Outcome ptas = Run(
      {"solve", scene, "--assigner", "line-ptas", "--objective", "min-error", "--epsilon", "0.25"});
  ASSERT_EQ(ptas.exit_code, 0) << ptas.err;
  const Outcome exact = Run({"solve", scene, "--assigner", "exact", "--objective", "min-error"});
  ASSERT_EQ(exact.exit_code, 0) << exact.err;
  EXPECT_NEAR(ptas.Json()["total_error"].get<double>(), exact.Json()["total_error"].get<double>(),
              1e-12);

  const Outcome too_large = Run(
      {"solve", scene, "--assigner", "line-ptas", "--objective", "min-error", "--epsilon", "2"});
  EXPECT_EQ(too_large.exit_code, 2);
  EXPECT_EQ(too_large.err,
            "command line: --epsilon: assigner 'line-ptas': epsilon must be in (0, 1], got 2\n");
  const Outcome not_taken = Run({"solve", scene, "--assigner", "greedy", "--epsilon", "0.3"});
  EXPECT_EQ(not_taken.exit_code, 2);
  EXPECT_EQ(not_taken.err,
            "command line: --epsilon: assigner 'greedy' takes no parameter 'epsilon' (it takes "
            "none)\n");
  const Outcome unknown = Run({"solve", scene, "--assigner", "bogus", "--epsilon", "0.5"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err.rfind("command line: --assigner: unknown assigner 'bogus'", 0), 0u)
      << unknown.err;
  const Outcome listing = Run({"assigners"});
  EXPECT_NE(listing.out.find("--param epsilon=X: in (0, 1]"), std::string::npos);
}

TEST_F(FoaTest, SwapSizeReaches3LocalAndNoOtherAssigner) {
  for (const char* swap_size : {"3", "4"}) {
    const Outcome outcome = Run({"solve", kExplicit, "--assigner", "3-local", "--objective",
                                 "min-error", "--swap-size", swap_size});
    ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
    EXPECT_EQ(outcome.Json()["num_tracks"], 2);
    EXPECT_EQ(outcome.Json()["total_error"], 2.5);
  }
  const Outcome too_large = Run({"solve", kExplicit, "--assigner", "3-local", "--swap-size", "5"});
  EXPECT_EQ(too_large.exit_code, 2);
  EXPECT_EQ(too_large.err, "command line: --swap-size: must be an integer in [3, 4], got 5\n");
  const Outcome not_taken = Run({"solve", kExplicit, "--assigner", "2-local", "--swap-size", "4"});
  EXPECT_EQ(not_taken.exit_code, 2);
  EXPECT_EQ(not_taken.err,
            "command line: --swap-size: assigner '2-local' takes no parameter 'swap-size' (it "
            "takes none)\n");
  const Outcome listing = Run({"assigners"});
  EXPECT_NE(listing.out.find("--param swap-size=X: 3 or 4"), std::string::npos);
  EXPECT_NE(listing.out.find("OPT count / ours <= 1.8"), std::string::npos);
}

// --param NAME=VALUE reaches every declared parameter; its answers are
// those of the one-parameter flags it stands for.
TEST_F(FoaTest, ParamReachesTheDeclaredParametersAsTheirFlagsDo) {
  const std::vector<std::vector<std::string>> same = {
      {"--assigner", "3-local", "--objective", "min-error", "--swap-size", "4"},
      {"--assigner", "3-local", "--objective", "min-error", "--param", "swap-size=4"},
      {"--assigner", "lagrangian", "--gap", "0.5", "--iterations", "3"},
      {"--assigner", "lagrangian", "--param", "gap=0.5", "--param=iterations=3"},
      {"--assigner", "lagrangian", "--param", "iterations=3", "--gap", "0.5"}};
  for (const std::vector<std::string>& flags : same) {
    std::vector<std::string> arguments = {"solve", kExplicit};
    arguments.insert(arguments.end(), flags.begin(), flags.end());
    const Outcome outcome = Run(arguments);
    ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
    EXPECT_EQ(outcome.Json()["num_tracks"], 2);
    EXPECT_EQ(outcome.Json()["total_error"], 2.5);
  }
  // The iteration cap reaches lagrangian: at most 3 steps of each of its
  // two price searches.
  const Outcome capped = Run({"solve", kExplicit, "--assigner", "lagrangian", "--objective",
                              "min-error", "--param", "iterations=3"});
  ASSERT_EQ(capped.exit_code, 0) << capped.err;
  EXPECT_LE(capped.Json()["stats"]["iterations"].get<int>(), 6);
}

TEST_F(FoaTest, ABadParamIsOneLineNamingTheFlagAndTheParameter) {
  auto expect_error = [this](std::vector<std::string> flags, const std::string& line) {
    std::vector<std::string> arguments = {"solve", kExplicit};
    arguments.insert(arguments.end(), flags.begin(), flags.end());
    const Outcome outcome = Run(arguments);
    EXPECT_EQ(outcome.exit_code, 2);
    EXPECT_EQ(outcome.err, line + "\n");
    EXPECT_TRUE(outcome.out.empty());
  };
  expect_error({"--param", "epsilon"}, "command line: --param: must be NAME=VALUE, got 'epsilon'");
  expect_error({"--param", "=0.5"}, "command line: --param: must be NAME=VALUE, got '=0.5'");
  expect_error({"--assigner", "3-local", "--param", "swap-size=four"},
               "command line: --param swap-size: must be a number, got 'four'");
  expect_error({"--assigner", "3-local", "--param", "swap-size="},
               "command line: --param swap-size: must be a number, got ''");
  expect_error({"--assigner", "greedy", "--param", "epsilon=0.5"},
               "command line: --param epsilon: assigner 'greedy' takes no parameter 'epsilon' (it "
               "takes none)");
  expect_error({"--assigner", "lagrangian", "--param", "epsilon=0.5"},
               "command line: --param epsilon: assigner 'lagrangian' takes no parameter 'epsilon' "
               "(it takes: gap, iterations)");
  expect_error({"--assigner", "3-local", "--param", "swap-size=5"},
               "command line: --param swap-size: assigner '3-local': swap-size must be 3 or 4, "
               "got 5");
  expect_error({"--assigner", "3-local", "--param", "swap-size=3", "--param", "swap-size=4"},
               "command line: --param swap-size: given twice");
  expect_error({"--assigner", "3-local", "--swap-size", "3", "--param", "swap-size=3"},
               "command line: --param swap-size: given twice, also as --swap-size");
  // A refusal among several parameters names every flag that gave one; the
  // message names the parameter.
  expect_error({"--assigner", "lagrangian", "--gap", "0.1", "--param", "iterations=-1"},
               "command line: --gap, --param iterations: assigner 'lagrangian': iterations must "
               "be an integer in [0, 10^9]");
}

}  // namespace
}  // namespace foa::cli_testing
