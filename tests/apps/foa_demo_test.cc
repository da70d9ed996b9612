// `foa demo` end to end: the --json contract, the output folder (the
// replay's page with --no-replay and --replay-particles), the table, and
// bad input — a bad scenario file, a bad flag, an unknown name (at its
// line), an --out that is a file — as one line on stderr, exit 2, and no
// output directory created or touched.
#include <filesystem>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "foa_cli_fixture.h"

namespace foa::cli_testing {
namespace {

const std::string kExample = FOA_EXAMPLE_PLUGIN;

class FoaDemoTest : public FoaTest {
 protected:
  // The lines of `text`.
  static std::vector<std::string> Lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

TEST_F(FoaDemoTest, JsonFollowsTheContractAndTheFolderHoldsTheRun) {
  const std::string out = PathOf("out");
  const Outcome run = Run({"demo", "--steps", "4", "--seed", "9", "--json", "--out", out});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = run.Json();
  EXPECT_EQ(json["steps"], 4);
  EXPECT_EQ(json["seed"], 9);
  for (const char* name : {"greedy", "2-local", "lagrangian"}) {
    const nlohmann::json& strategy = json["strategies"][name];
    for (const char* field :
         {"mean_valid_tracks", "rmse", "untracked_target_steps", "assign_seconds_per_step"}) {
      EXPECT_TRUE(strategy[field].is_number()) << name << " " << field << ": " << strategy;
    }
    // 10 targets over 4 steps: at most 40 untracked target-steps.
    EXPECT_LE(strategy["untracked_target_steps"].get<int>(), 40) << name;
  }
  ASSERT_TRUE(json["improvement_percent"].is_number()) << json;
  const double greedy = json["strategies"]["greedy"]["mean_valid_tracks"];
  const double two_local = json["strategies"]["2-local"]["mean_valid_tracks"];
  EXPECT_NEAR(json["improvement_percent"].get<double>(), 100 * (two_local - greedy) / greedy, 1e-9);

  // The folder: the same summary, one CSV row per step and strategy, pictures.
  EXPECT_EQ(ReadAll(out + "/summary.json"), run.out);
  const std::vector<std::string> rows = Lines(ReadAll(out + "/steps.csv"));
  ASSERT_EQ(rows.size(), 1u + 4 * 3);  // 4 steps, 3 strategies
  EXPECT_EQ(rows[0].rfind("step,strategy,candidates,valid_tracks,greedy_tracks,tracked_targets,"
                          "rmse,assign_seconds",
                          0),
            0u)
      << rows[0];
  EXPECT_EQ(rows[1].rfind("1,greedy,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[11].rfind("4,2-local,", 0), 0u) << rows[11];
  EXPECT_EQ(rows[12].rfind("4,lagrangian,", 0), 0u) << rows[12];
  for (const char* picture : {"scene.png", "valid_tracks.png", "scene.svg", "valid_tracks.svg"}) {
    EXPECT_TRUE(fs::is_regular_file(out + "/" + picture)) << picture;
  }
  EXPECT_EQ(ReadAll(out + "/scene.png").substr(1, 3), "PNG");
  // And the replay page (tests/replay/ opens it in a browser).
  const std::string page = ReadAll(out + "/replay.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("id=\"foa-replay-data\">Rk9BU"), std::string::npos);  // base64 of "FOAR"
}

// The default demo (its 200 steps, three strategies, 50 particles a target
// in the page) writes a replay.html under the 5 MB it is allowed
// (docs/PERFORMANCE.md, "The replay": 1.3 MB when measured).
TEST_F(FoaDemoTest, TheDefaultDemosReplayStaysUnderFiveMegabytes) {
  const std::string out = PathOf("default");
  const Outcome run = Run({"demo", "--json", "--out", out});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::uintmax_t bytes = fs::file_size(out + "/replay.html");
  EXPECT_GT(bytes, 100'000u);
  EXPECT_LT(bytes, 5'000'000u);
}

TEST_F(FoaDemoTest, NoReplayLeavesItOutAndReplayParticlesShapeIt) {
  const std::string out = PathOf("plain");
  ASSERT_EQ(Run({"demo", "--steps", "2", "--no-replay", "--out", out}).exit_code, 0);
  EXPECT_TRUE(fs::is_regular_file(out + "/steps.csv"));
  EXPECT_FALSE(fs::exists(out + "/replay.html"));
  // Fewer particles a target, a smaller page: 10 targets x 3 strategies x 2
  // steps x 50 particles of 2 bytes, 4/3 of that in base64, go.
  const std::string many = PathOf("many"), none = PathOf("none");
  ASSERT_EQ(Run({"demo", "--steps", "2", "--out", many}).exit_code, 0);
  ASSERT_EQ(Run({"demo", "--steps", "2", "--replay-particles", "0", "--out", none}).exit_code, 0);
  EXPECT_GE(fs::file_size(many + "/replay.html") - fs::file_size(none + "/replay.html"),
            4 * 10 * 3 * 2 * 50 * 2 / 3);
  ExpectBadInput({"demo", "--replay-particles", "-1", "--out", out}, "command line",
                 "--replay-particles", "[0, 100000], got -1");
  ExpectBadInput({"demo", "--no-replay", "--replay-particles", "5", "--out", out}, "command line",
                 "--replay-particles", "has no replay to shape with --no-replay");
}

// A replay whose steps cannot fit its budget is bad input, refused before
// the run: the folder of the run before is left as it was, replay.html too.
TEST_F(FoaDemoTest, AReplayTooLargeForItsBudgetWritesNothing) {
  const std::string out = PathOf("kept");
  ASSERT_EQ(Run({"demo", "--steps", "2", "--out", out}).exit_code, 0);
  const std::string page = ReadAll(out + "/replay.html");
  const std::string scenario = Write("crowd.yaml",
                                     "strategies: [greedy, 2-local]\n"
                                     "filter: {particles: 10}\n"
                                     "scatter_cameras: {count: 4}\n"
                                     "scatter_targets: {count: 100}\n");
  // 2 strategies x 100 targets x 100,000 particles of 2 bytes: 38 MiB a step.
  ExpectBadInput({"demo", "--scenario", scenario, "--replay-particles", "100000", "--out", out},
                 "command line", "--replay-particles",
                 "a step of the replay would take 38.2 MiB with 100000 particles a target, more "
                 "than its 32.0 MiB budget");
  EXPECT_EQ(ReadAll(out + "/replay.html"), page);
}

TEST_F(FoaDemoTest, WithoutJsonItPrintsTheTableAndStillWritesTheFolder) {
  const std::string out = PathOf("table-out");
  const Outcome run = Run({"demo", "--steps", "3", "--out", out, "--threads", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("valid tracks"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("2-local over greedy"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("wrote " + out), std::string::npos) << run.out;
  EXPECT_TRUE(fs::is_regular_file(out + "/summary.json"));
}

TEST_F(FoaDemoTest, TheShippedScenarioFileIsTheDefault) {
  const Outcome embedded = Run({"demo", "--steps", "2", "--json", "--out", PathOf("a")});
  const Outcome file =
      Run({"demo", "--scenario", std::string(FOA_TEST_DATA_DIR) + "/../../scenarios/demo.yaml",
           "--steps", "2", "--json", "--out", PathOf("b")});
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;
  ASSERT_EQ(file.exit_code, 0) << file.err;
  EXPECT_EQ(embedded.Json()["scenario"], "default");
  for (const char* name : {"greedy", "2-local"}) {
    for (const char* field : {"mean_candidates", "mean_valid_tracks", "rmse"}) {
      EXPECT_EQ(embedded.Json()["strategies"][name][field], file.Json()["strategies"][name][field])
          << name << " " << field;
    }
  }
}

// Line 4 holds the bad field; nothing is simulated or written.
TEST_F(FoaDemoTest, ABadScenarioNamesLineAndFieldAndWritesNothing) {
  const std::string scenario = Write("bad.yaml",
                                     "steps: 3\n"
                                     "scatter_cameras: {count: 4}\n"
                                     "scatter_targets: {count: 2}\n"
                                     "filter: {particles: 0}\n");
  const std::string out = PathOf("never");
  ExpectBadInput({"demo", "--scenario", scenario, "--out", out}, scenario + ":4",
                 "/filter/particles", "got 0");
  EXPECT_FALSE(fs::exists(out));

  // An existing folder is left as it was.
  const std::string kept = PathOf("kept");
  fs::create_directory(kept);
  Write("kept/steps.csv", "old\n");
  ExpectBadInput({"demo", "--scenario", scenario, "--out", kept}, scenario + ":4",
                 "/filter/particles", "got 0");
  EXPECT_EQ(ReadAll(kept + "/steps.csv"), "old\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(kept), fs::directory_iterator()), 1);
}

// 5,000 cameras all seeing one target make 12.5 million pairs, past the
// builder's limit of 10^7: found in the run, it is still the scenario
// file's error, one line naming the file, the target and the step.
TEST_F(FoaDemoTest, ATargetSeenByTooManyCamerasIsTheScenariosError) {
  const std::string scenario = Write("crowd.yaml",
                                     "steps: 2\n"
                                     "region: {min: [0, 0], max: [10, 10]}\n"
                                     "scatter_cameras: {count: 5000}\n"
                                     "targets: [{position: [5, 5]}]\n");
  const std::string out = PathOf("never");
  ExpectBadInput({"demo", "--scenario", scenario, "--out", out}, scenario, "/targets/0",
                 "step 1: seen by 5000 sensors");
  EXPECT_FALSE(fs::exists(out));
}

// A box of +-1e308 is infinitely wide: scattered cameras came out at
// infinity, and the error, found in the run, named neither line nor field.
// Refused where it is written now, and nothing is written.
TEST_F(FoaDemoTest, NumbersThatOverflowAreRefusedAtTheirLine) {
  const std::string scenario = Write("huge.yaml",
                                     "scatter_cameras: {count: 6}\n"
                                     "region: {min: [-1e308, -1e308], max: [1e308, 1e308]}\n"
                                     "targets: [{position: [1, 0]}]\n");
  const std::string out = PathOf("never");
  ExpectBadInput({"demo", "--scenario", scenario, "--out", out}, scenario + ":2", "/region/min",
                 "got [-1e+308, -1e+308]");
  EXPECT_FALSE(fs::exists(out));
}

// The demo's scenario is held to the same rules as solve's inputs.
TEST_F(FoaDemoTest, TheScenarioIsARegularFileWithinTheSizeLimit) {
  const std::string out = PathOf("never");
  ExpectBadInput({"demo", "--scenario", "/dev/zero", "--out", out}, "/dev/zero", "",
                 "cannot read: not a regular file");
  const std::string scenario = Write("small.yaml", "steps: 2\n");
  ExpectBadInput({"demo", "--scenario", scenario, "--max-input-bytes", "8", "--out", out}, scenario,
                 "", "cannot read: 9 bytes, more than the limit of 8");
  ExpectBadInput({"experiment", "line", "--scenario", scenario, "--max-input-bytes", "8"}, scenario,
                 "", "cannot read: 9 bytes, more than the limit of 8");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(FoaDemoTest, BadFlagsAndNamesAreOneLineErrors) {
  const std::string out = PathOf("never");
  ExpectBadInput({"demo", "--steps", "0", "--out", out}, "command line", "--steps",
                 "[1, 100000000], got 0");
  ExpectBadInput({"demo", "--steps", "2.5", "--out", out}, "command line", "--steps",
                 "must be an integer");
  ExpectBadInput({"demo", "--seed", "-3", "--out", out}, "command line", "--seed", "got '-3'");
  ExpectBadInput({"demo", "--threads", "0", "--out", out}, "command line", "--threads",
                 "[1, 1024]");
  // 10^8 steps of the default's 10 targets: a truth of 10^8 x 10 x 16 B =
  // 15 GiB alone, refused before the run rather than ending in bad_alloc.
  ExpectBadInput({"demo", "--steps", "100000000", "--out", out}, "command line", "--steps",
                 "GiB of memory, more than the 8 GiB limit");
  ExpectBadInput({"demo", "--metric", "no-such-metric", "--out", out}, "command line", "--metric",
                 "unknown metric 'no-such-metric'");
  const std::string scenario = Write("strategies.yaml",
                                     "steps: 2\n"
                                     "strategies: [greedy, no-such-assigner]\n"
                                     "scatter_cameras: {count: 4}\n"
                                     "scatter_targets: {count: 2}\n");
  // Line 2 holds the strategies.
  ExpectBadInput({"demo", "--scenario", scenario, "--out", out}, scenario + ":2", "/strategies/1",
                 "unknown assigner 'no-such-assigner'");
  const Outcome named = Run({"demo", "--scenario", scenario, "--out", out});
  EXPECT_EQ(named.err.rfind(scenario + ":2: /strategies/1: unknown assigner 'no-such-assigner'", 0),
            0u)
      << named.err;
  ExpectBadInput({"demo", "--scenario", PathOf("missing.yaml"), "--out", out},
                 PathOf("missing.yaml"), "", "cannot open");
  EXPECT_FALSE(fs::exists(out));
}

// An --out that is an existing file fails at once, before the run: with an
// unknown metric too, which RunDemo would report first, the error is the
// folder's. The file is left as it was.
// Memory that runs out is one line and status 1 (docs/reliability.md), on
// the main thread and on the workers alike: 10^7 particles for each of two
// targets need more than the 1 GB of address space the shell leaves foa.
// (AddressSanitizer reserves terabytes of address space, so not under it.)
TEST_F(FoaDemoTest, MemoryThatRunsOutIsOneLineAndStatusOne) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "an address-space limit stops AddressSanitizer itself";
#endif
  const std::string scenario = Write("heavy.yaml",
                                     "cameras: [{position: [0, 0]}, {position: [10, 0]}]\n"
                                     "targets: [{position: [5, 5]}, {position: [6, 5]}]\n"
                                     "filter: {particles: 10000000}\n");
  const std::vector<std::string> within_1gb = {"/bin/sh", "-c", "ulimit -v 1000000 && exec \"$@\"",
                                               "sh"};
  for (const char* threads : {"1", "2"}) {
    const std::string out = PathOf(std::string("never") + threads);
    const Outcome outcome =
        Run({"demo", "--scenario", scenario, "--steps", "2", "--threads", threads, "--out", out},
            within_1gb);
    EXPECT_EQ(outcome.exit_code, 1) << threads << " " << outcome.err;
    EXPECT_EQ(outcome.err, "foa: internal error: std::bad_alloc\n") << threads;
    EXPECT_FALSE(fs::exists(out)) << threads;
  }
}

TEST_F(FoaDemoTest, AnOutThatIsAFileFailsBeforeTheRun) {
  const std::string file = Write("a-file", "keep\n");
  ExpectBadInput({"demo", "--out", file}, file, "",
                 "cannot create the output directory: not a directory");
  ExpectBadInput({"demo", "--out", file, "--metric", "no-such-metric"}, file, "",
                 "not a directory");
  EXPECT_EQ(ReadAll(file), "keep\n");
}

// The example plugin's metric rates bearing pairs too (sqrt det P times a
// range penalty, m^2).
TEST_F(FoaDemoTest, APluginMetricDrivesTheDemo) {
  const Outcome run = Run({"demo", "--plugin", kExample, "--metric", "long-range-penalty",
                           "--steps", "3", "--json", "--out", PathOf("plugin")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = run.Json();
  EXPECT_EQ(json["metric"], "long-range-penalty");
  EXPECT_GT(json["strategies"]["greedy"]["mean_candidates"].get<double>(), 0.0) << json;
}

}  // namespace
}  // namespace foa::cli_testing
