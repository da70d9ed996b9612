// `foa experiment line|circle`: the --json contract, same seed same
// numbers, the --out folder, scenario files, and bad input (an empty
// --scenario, a --out that is a file) as one line with exit 2 and nothing
// written or run.
#include <filesystem>
#include <set>

#include "foa_cli_fixture.h"

namespace foa::cli_testing {
namespace {

// The contract's object: experiment, steps, seed and per strategy mse,
// variance (both finite, >= 0) and reassignments (at most (steps - 1) x
// targets; 0 for static).
void ExpectContract(const nlohmann::json& json, const std::string& experiment, int steps,
                    std::uint64_t seed, const std::set<std::string>& strategies) {
  EXPECT_EQ(json["experiment"], experiment);
  EXPECT_EQ(json["steps"], steps);
  EXPECT_EQ(json["seed"].get<std::uint64_t>(), seed);
  const long long possible = json["possible_reassignments"].get<long long>();
  EXPECT_EQ(possible, (steps - 1) * json["targets"].get<long long>());
  std::set<std::string> names;
  for (const auto& [name, figures] : json["strategies"].items()) {
    names.insert(name);
    EXPECT_GE(figures["mse"].get<double>(), 0.0) << name;
    EXPECT_GE(figures["variance"].get<double>(), 0.0) << name;
    EXPECT_GE(figures["reassignments"].get<long long>(), 0) << name;
    EXPECT_LE(figures["reassignments"].get<long long>(), possible) << name;
  }
  EXPECT_EQ(names, strategies);
  EXPECT_EQ(json["strategies"]["static"]["reassignments"], 0);
}

TEST_F(FoaTest, ExperimentJsonFollowsTheContract) {
  const Outcome line = Run({"experiment", "line", "--steps", "300", "--json"});
  ASSERT_EQ(line.exit_code, 0) << line.err;
  EXPECT_EQ(std::count(line.out.begin(), line.out.end(), '\n'), 1);
  ExpectContract(line.Json(), "line", 300, 1, {"static", "greedy", "line-2approx"});

  const Outcome circle = Run({"experiment", "circle", "--steps", "200", "--seed", "5", "--json"});
  ASSERT_EQ(circle.exit_code, 0) << circle.err;
  ExpectContract(circle.Json(), "circle", 200, 5, {"static", "greedy", "circle-1.42"});
}

TEST_F(FoaTest, ExperimentSameSeedSameNumbers) {
  const std::vector<std::string> arguments = {"experiment", "line", "--steps", "200", "--json"};
  const Outcome first = Run(arguments);
  const Outcome again = Run(arguments);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.out, again.out);
  std::vector<std::string> other = arguments;
  other.insert(other.end(), {"--seed", "2"});
  const Outcome different = Run(other);
  ASSERT_EQ(different.exit_code, 0) << different.err;
  EXPECT_NE(first.Json()["strategies"]["line-2approx"]["mse"],
            different.Json()["strategies"]["line-2approx"]["mse"]);
}

// Bearings of 1e-300 degrees: the whitened residuals overflow, Ceres gives
// up on every refinement (the experiment keeps the crossing) and says so
// through glog, once per refinement. That is for --log-level debug only:
// at the default, and at off, stderr stays empty.
TEST_F(FoaTest, CeresSpeaksOnlyAtLogLevelDebug) {
  const std::string scenario = Write("tiny-sigma.yaml", "cameras: {sigma_deg: 1e-300}\n");
  const std::vector<std::string> run = {"experiment", "line", "--scenario", scenario,
                                        "--steps",    "20",   "--json"};
  for (const std::vector<std::string>& level : std::vector<std::vector<std::string>>{
           {}, {"--log-level", "off"}, {"--log-level", "error"}}) {
    std::vector<std::string> arguments = level;
    arguments.insert(arguments.end(), run.begin(), run.end());
    const Outcome quiet = Run(arguments);
    EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
    EXPECT_EQ(quiet.err, "") << (level.empty() ? "default" : level[1]);
  }
  std::vector<std::string> arguments = {"--log-level", "debug"};
  arguments.insert(arguments.end(), run.begin(), run.end());
  const Outcome verbose = Run(arguments);
  EXPECT_EQ(verbose.exit_code, 0) << verbose.err;
  EXPECT_NE(verbose.err, "");
}

// Noise so large that the robots' filters meet numerically singular
// updates, each with a warning: the experiment counts on, exits 0 and keeps
// stderr empty unless --log-level asks for warnings.
TEST_F(FoaTest, ExperimentWarningsStayOffTheTerminalUnlessAsked) {
  const std::string scenario =
      Write("wild.yaml",
            "steps: 50\n"
            "dt: 1e-9\n"
            "sensors: {count: 32, radius: 1e9, sigma: 1e-300}\n"
            "robots: {count: 16, region_radius: 999999999, speed: 1e9, acceleration_noise: 1e9,"
            " max_speed: 1e9}\n"
            "odometry_sigma: 1e9\n"
            "initial_sigma: 1e9\n");
  const Outcome quiet = Run({"experiment", "circle", "--scenario", scenario, "--json"});
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  const Outcome warned =
      Run({"--log-level", "warn", "experiment", "circle", "--scenario", scenario, "--json"});
  EXPECT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_NE(warned.err.find("singular"), std::string::npos) << warned.err;
}

TEST_F(FoaTest, ExperimentTablePrintsThePapersFigures) {
  const Outcome run = Run({"experiment", "line", "--steps", "100"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* text : {"3.2.3", "static", "greedy", "line-2approx", "15.30", "2.69"}) {
    EXPECT_NE(run.out.find(text), std::string::npos) << text << "\n" << run.out;
  }
}

TEST_F(FoaTest, ExperimentOutWritesTheFolder) {
  const std::string out = PathOf("results/circle");
  const Outcome run = Run({"experiment", "circle", "--steps", "120", "--out", out, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::set<std::string> files;
  for (const auto& entry : fs::directory_iterator(out)) {
    files.insert(entry.path().filename().string());
  }
  EXPECT_EQ(files, (std::set<std::string>{"summary.json", "errors.csv", "errors.png", "errors.svg",
                                          "replay.html"}));
  EXPECT_EQ(ReadAll(fs::path(out) / "summary.json"), run.out);
  const std::string csv = ReadAll(fs::path(out) / "errors.csv");
  // A header and one row per step and strategy.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 120 * 3);
  EXPECT_EQ(ReadAll(fs::path(out) / "errors.png").substr(1, 3), "PNG");

  // Without --json the table, and where the files went.
  const Outcome table = Run({"experiment", "circle", "--steps", "20", "--out", out});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("wrote " + out + "/: summary.json, errors.csv"), std::string::npos)
      << table.out;

  // --no-replay: the folder without replay.html.
  const std::string plain = PathOf("results/plain");
  ASSERT_EQ(Run({"experiment", "line", "--steps", "20", "--no-replay", "--out", plain}).exit_code,
            0);
  EXPECT_TRUE(fs::is_regular_file(fs::path(plain) / "errors.csv"));
  EXPECT_FALSE(fs::exists(fs::path(plain) / "replay.html"));
}

TEST_F(FoaTest, ExperimentReadsAScenarioAndTheFlagsOverrideIt) {
  const std::string scenario =
      Write("line.yaml", "steps: 40\nseed: 3\ntargets:\n  count: 2\n  step_sigma: 0.5\n");
  const Outcome run = Run({"experiment", "line", "--scenario", scenario, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ExpectContract(run.Json(), "line", 40, 3, {"static", "greedy", "line-2approx"});
  EXPECT_EQ(run.Json()["targets"], 2);
  const Outcome overridden =
      Run({"experiment", "line", "--scenario", scenario, "--steps", "25", "--seed", "4", "--json"});
  ASSERT_EQ(overridden.exit_code, 0) << overridden.err;
  ExpectContract(overridden.Json(), "line", 25, 4, {"static", "greedy", "line-2approx"});
}

TEST_F(FoaTest, ExperimentBadScenarioIsOneLocatedLineAndWritesNothing) {
  const std::string scenario =
      Write("bad.yaml", "steps: 10\ncameras:\n  x: [0, 10, 20, 30]\n  colour: red\n");
  const std::string out = PathOf("never");
  ExpectBadInput({"experiment", "line", "--scenario", scenario, "--out", out}, scenario + ":4",
                 "/cameras/colour", "unknown field 'colour'");
  EXPECT_FALSE(fs::exists(out));

  const std::string circle = Write("circle.yaml", "sensors:\n  count: 18\n");
  ExpectBadInput({"experiment", "circle", "--scenario", circle, "--out", out}, circle + ":2",
                 "/sensors/count", "multiple of 4");
  EXPECT_FALSE(fs::exists(out));

  ExpectBadInput({"experiment", "circle", "--scenario", PathOf("missing.yaml"), "--out", out},
                 PathOf("missing.yaml"), "", "");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(FoaTest, ExperimentOutOnAFileFailsBeforeRunning) {
  // --out naming an existing file can never be written: one line, exit 2,
  // at once. The check comes before the run: a million steps (well over a
  // minute of work) are asked for, and the file is left as it was.
  const std::string file = Write("results", "not a folder\n");
  ExpectBadInput({"experiment", "line", "--steps", "1000000", "--out", file, "--json"}, file, "",
                 "not a directory");
  EXPECT_EQ(ReadAll(file), "not a folder\n");
  // The options are checked before the scenario is read, too.
  ExpectBadInput({"experiment", "circle", "--scenario", PathOf("missing.yaml"), "--out", file},
                 file, "", "not a directory");
}

TEST_F(FoaTest, ExperimentStrategiesChooseWhatRuns) {
  const Outcome line = Run({"experiment", "line", "--steps", "50", "--json", "--strategies",
                            "static,lagrangian,2-local"});
  ASSERT_EQ(line.exit_code, 0) << line.err;
  ExpectContract(line.Json(), "line", 50, 1, {"static", "lagrangian", "2-local"});
  ExpectBadInput({"experiment", "line", "--strategies", "static,nope"}, "command line",
                 "--strategies", "unknown strategy 'nope'");
  ExpectBadInput({"experiment", "circle", "--strategies", "line-greedy"}, "command line",
                 "--strategies", "cannot run here");
}

TEST_F(FoaTest, ExperimentBadFlagsAreOneLineErrors) {
  ExpectBadInput({"experiment", "line", "--steps", "abc"}, "command line", "--steps", "");
  ExpectBadInput({"experiment", "line", "--steps", "0"}, "command line", "--steps", "[1, ");
  ExpectBadInput({"experiment", "circle", "--steps", "2000000"}, "command line", "--steps",
                 "1000000");
  ExpectBadInput({"experiment", "circle", "--seed", "1.5"}, "command line", "--seed", "'1.5'");
  ExpectBadInput({"experiment", "circle", "--seed", "-3"}, "command line", "--seed", "");
  ExpectBadInput({"experiment", "line", "--out", ""}, "command line", "--out", "directory");
  // An empty --scenario is a mistake, not a request for the built-in one.
  ExpectBadInput({"experiment", "line", "--scenario", "", "--json"}, "command line", "--scenario",
                 "needs a file name");
  for (const std::vector<std::string>& arguments : {std::vector<std::string>{"experiment"},
                                                    {"experiment", "square"},
                                                    {"experiment", "line", "--colour", "red"}}) {
    const Outcome run = Run(arguments);
    EXPECT_EQ(run.exit_code, 2) << arguments.back();
    EXPECT_TRUE(run.OneErrorLine()) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
}

}  // namespace
}  // namespace foa::cli_testing
