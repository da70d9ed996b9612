// `foa bench`: one JSON object with the contract's fields, consistent with
// each other; options out of range are one-line errors with exit 2.
#include "foa_cli_fixture.h"

namespace foa::cli_testing {
namespace {

TEST_F(FoaTest, BenchPfPrintsItsFiguresAndTracks) {
  const Outcome run = Run({"bench", "pf", "--particles", "2000", "--steps", "20", "--threads", "2"});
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

TEST_F(FoaTest, BenchOptionsOutOfRangeAreOneLineErrors) {
  for (const std::vector<std::string>& arguments :
       {std::vector<std::string>{"bench", "pf", "--particles", "0"},
        {"bench", "pf", "--steps", "-3"},
        {"bench", "pf", "--threads", "abc"},
        {"bench", "metric", "--candidates", "0"},
        {"bench", "metric", "--seed", "-1"},
        {"bench", "line", "--targets", "0"},
        {"bench", "circle", "--targets", "100000000"},
        {"bench"}}) {
    const Outcome run = Run(arguments);
    EXPECT_EQ(run.exit_code, 2) << arguments.back();
    EXPECT_TRUE(run.OneErrorLine()) << run.err;
    EXPECT_TRUE(run.out.empty());
  }
}

}  // namespace
}  // namespace foa::cli_testing
