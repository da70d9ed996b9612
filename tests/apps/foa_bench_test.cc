// `foa bench`: one JSON object with the contract's fields, consistent with
// each other; options out of range are one-line errors with exit 2.
#include "foa_cli_fixture.h"

namespace foa::cli_testing {
namespace {

TEST_F(FoaTest, BenchPfPrintsItsFiguresAndTracks) {
  const Outcome run =
      Run({"bench", "pf", "--particles", "2000", "--steps", "20", "--threads", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = run.Json();
  EXPECT_EQ(json["particles"], 2000);
  EXPECT_EQ(json["steps"], 20);
  EXPECT_EQ(json["threads"], 2);
  const double seconds = json["seconds"];
  ASSERT_GT(seconds, 0.0);
  // The rate is particles * steps / seconds.
  EXPECT_NEAR(json["particle_updates_per_second"].get<double>(), 2000 * 20 / seconds,
              1e-9 * 2000 * 20 / seconds);
  EXPECT_GT(json["cpu_seconds"].get<double>(), 0.0);
  // The filter follows the target: its sensors are 100 m apart and see it at
  // about 60 m with 1 degree of noise, about 1 m across; 10 m would be lost.
  EXPECT_LT(json["rms_position_error"].get<double>(), 10.0);
}

TEST_F(FoaTest, BenchMetricRoundsUpToWholeTargets) {
  const Outcome run = Run({"bench", "metric", "--candidates", "1000"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = run.Json();
  // 20 sensors a target make 190 triples: 1000 rounds up to 6 targets, 1140.
  EXPECT_EQ(json["candidates"], 1140);
  EXPECT_GE(json["seconds"].get<double>(), 0.0);
}

TEST_F(FoaTest, BenchLineAndCirclePrintTheirTimesBesideASort) {
  for (const char* command : {"line", "circle"}) {
    const Outcome run = Run({"bench", command, "--targets", "1000"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json json = run.Json();
    EXPECT_EQ(json["targets"], 1000) << command;
    EXPECT_GT(json["seconds"].get<double>(), 0.0) << command;
    EXPECT_GT(json["sort_seconds"].get<double>(), 0.0) << command;
  }
}

// Assigners side by side, every answer certified: lagrangian starts from
// greedy, so it has at least greedy's tracks; every gap is a fraction.
TEST_F(FoaTest, BenchAssignCertifiesEveryAnswer) {
  const Outcome run = Run({"bench", "assign", "--targets", "30", "--assigners", "greedy,lagrangian",
                           "--family", "scattered", "--cameras", "60"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = run.Json();
  EXPECT_EQ(json["targets"], 30);
  EXPECT_EQ(json["sensors"], 60);
  EXPECT_FALSE(json["processor"].get<std::string>().empty());
  ASSERT_EQ(json["assigners"].size(), 2u);
  const nlohmann::json& greedy = json["assigners"][0];
  const nlohmann::json& lagrangian = json["assigners"][1];
  EXPECT_GE(lagrangian["tracks"].get<int>(), greedy["tracks"].get<int>());
  for (const nlohmann::json& row : json["assigners"]) {
    EXPECT_LE(row["tracks"].get<int>(), row["upper_bound"].get<int>()) << row;
    EXPECT_LE(row["lower_bound"].get<double>(), row["total_error"].get<double>()) << row;
    EXPECT_GE(row["gap"].get<double>(), 0.0) << row;
    EXPECT_LE(row["gap"].get<double>(), 1.0) << row;
  }
  EXPECT_GT(json["build_seconds"].get<double>(), 0.0);

  // Without the bound: greedy's answer, no certificate (lagrangian proves
  // its bounds itself either way).
  const Outcome plain = Run({"bench", "assign", "--targets", "30", "--assigners", "greedy",
                             "--family", "scattered", "--cameras", "60", "--no-bound"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const nlohmann::json unbounded = plain.Json()["assigners"][0];
  EXPECT_EQ(unbounded["tracks"], greedy["tracks"]);
  EXPECT_EQ(unbounded["total_error"], greedy["total_error"]);
  EXPECT_FALSE(unbounded.contains("upper_bound") || unbounded.contains("lower_bound") ||
               unbounded.contains("gap"))
      << unbounded;
  const Outcome bad = Run({"bench", "assign", "--family", "grid"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--family"), std::string::npos) << bad.err;
}

// The demo's loop on the default scenario (10 targets, 3 strategies), 3
// steps: the figures of one run, and nothing on stderr.
TEST_F(FoaTest, BenchDemoPrintsOneJsonLine) {
  const Outcome run = Run({"bench", "demo", "--steps", "3"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  const nlohmann::json json = run.Json();
  EXPECT_EQ(json["scenario"], "default");
  EXPECT_EQ(json["steps"], 3);
  EXPECT_EQ(json["threads"], 1);
  EXPECT_EQ(json["cameras"], 20);
  EXPECT_EQ(json["targets"], 10);
  EXPECT_EQ(json["particles_per_target"], 1000);
  EXPECT_EQ(json["strategies"], 3);
  const double seconds = json["seconds"];
  ASSERT_GT(seconds, 0.0);
  EXPECT_GT(json["steps_per_second"].get<double>(), 0.0);
  EXPECT_NEAR(json["steps_per_second"].get<double>(), 3 / seconds, 1e-9 * 3 / seconds);
  double parts = 0.0;
  for (const char* part : {"filter", "metric", "build", "assign"}) {
    ASSERT_TRUE(json["seconds_by_part"][part].is_number()) << part;
    EXPECT_GE(json["seconds_by_part"][part].get<double>(), 0.0) << part;
    parts += json["seconds_by_part"][part].get<double>();
  }
  // One thread times every part inside the loop, and the loop inside the
  // run (the truth and the worlds' building are outside it).
  const double loop = json["loop_seconds"];
  EXPECT_GE(loop, parts);
  EXPECT_LT(loop, seconds);
}

// 20 particles a target are too few to follow the targets, so some filters
// collapse and re-spread (a warning each with --log-level warn); unless
// --log-level is given the bench silences them, as `foa demo` does.
TEST_F(FoaTest, BenchDemoSilencesTheFiltersWarnings) {
  const std::string scenario = Write("collapsing.yaml",
                                     "steps: 30\n"
                                     "seed: 7\n"
                                     "threshold: 2.0\n"
                                     "region: {min: [0, 0], max: [60, 60]}\n"
                                     "motion: {model: random-walk, step_sigma: 0.5}\n"
                                     "filter: {particles: 20, initial_sigma: 1.0}\n"
                                     "scatter_cameras: {count: 8, fov_deg: 180, range: 50}\n"
                                     "scatter_targets: {count: 4}\n");
  const Outcome loud = Run({"bench", "demo", "--scenario", scenario, "--log-level", "warn"});
  ASSERT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_NE(loud.err.find("re-spreading"), std::string::npos) << "no collapse to silence";
  const Outcome quiet = Run({"bench", "demo", "--scenario", scenario});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
  EXPECT_EQ(quiet.Json()["steps"], 30);
}

TEST_F(FoaTest, BenchScaleGivesEverySizeAndItsGrowth) {
  const Outcome run =
      Run({"bench", "scale", "--cameras", "40,400", "--assigners", "greedy", "--threshold", "1"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = run.Json();
  ASSERT_EQ(json["rows"].size(), 2u);
  EXPECT_EQ(json["rows"][0]["cameras"], 40);
  EXPECT_EQ(json["rows"][1]["targets"], 100);
  const double small = json["rows"][0]["decision_seconds"];
  const double large = json["rows"][1]["decision_seconds"];
  EXPECT_DOUBLE_EQ(json["rows"][1]["decision_seconds"].get<double>(),
                   json["rows"][1]["build_seconds"].get<double>() +
                       json["rows"][1]["assign_seconds"].get<double>());
  ASSERT_EQ(json["growth"].size(), 1u);  // from 40 to 400 cameras
  EXPECT_EQ(json["growth"][0]["from_cameras"], 40);
  EXPECT_DOUBLE_EQ(json["growth"][0]["decision_ratio"].get<double>(), large / small);
  EXPECT_FALSE(json["processor"].get<std::string>().empty());
}

TEST_F(FoaTest, BenchOptionsOutOfRangeAreOneLineErrors) {
  for (const std::vector<std::string>& arguments :
       {std::vector<std::string>{"bench", "pf", "--particles", "0"},
        {"bench", "pf", "--steps", "-3"},
        {"bench", "pf", "--threads", "abc"},
        {"bench", "metric", "--candidates", "0"},
        {"bench", "metric", "--seed", "-1"},
        {"bench", "line", "--targets", "0"},
        {"bench", "circle", "--targets", "100000000"},
        {"bench", "scale", "--cameras", "400,40"},
        {"bench", "scale", "--cameras", "3"},
        {"bench", "scale", "--threshold", "0"},
        {"bench", "scale", "--assigners", "nonesuch"},
        {"bench"}}) {
    const Outcome run = Run(arguments);
    EXPECT_EQ(run.exit_code, 2) << arguments.back();
    EXPECT_TRUE(run.OneErrorLine()) << run.err;
    EXPECT_TRUE(run.out.empty());
  }
}

}  // namespace
}  // namespace foa::cli_testing
