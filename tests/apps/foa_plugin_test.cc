// End-to-end tests of `--plugin` on the `foa` binary: the example plugin's
// metric and assigner through `solve`, `metrics` and `assigners`, and the
// refusals — missing file, not a shared library, no entry point, another ABI
// version, a name registered twice — each one line on stderr and exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foa/plugin_api.h"
#include "foa/sensor.h"
#include "foa_cli_fixture.h"

namespace {

using foa::cli_testing::FoaTest;
using foa::cli_testing::Outcome;

const std::string kData = FOA_TEST_DATA_DIR;
const std::string kExplicit = kData + "/explicit_small.json";
const std::string kScene = kData + "/scene_small.json";
const std::string kExample = FOA_EXAMPLE_PLUGIN;
const std::string kWrongVersion = FOA_WRONG_VERSION_PLUGIN;
const std::string kMisspeltEntryPoint = FOA_MISSPELT_ENTRY_POINT_PLUGIN;
const std::string kMetricOnly = FOA_METRIC_ONLY_PLUGIN;
const std::string kAssignerOnly = FOA_ASSIGNER_ONLY_PLUGIN;

// scene_small.json with long-range-penalty (sqrt(det P) times 1 + mean range
// / 10 m), min-error, exact. Cameras of sigma s = 1 degree each give
// u_perp u_perp^T / (s^2 r^2); with c = 1 / (25 s^2):
//  * target 1 at (3, 2), no prior, seen by cameras 2 and 3 only, both at
//    r = sqrt(5) with lines of sight at sin 0.8: sqrt(det P) = s^2 * 5 / 0.8 =
//    6.25 s^2;
//  * target 0 at (1, 2), prior 0.25 Id (J0 = 4 Id): cameras 0 and 1, both at
//    r = sqrt(5), u_perp = (-+2, 1) / sqrt(5), give J = diag(4 + 8 c, 4 + 2 c), so
//    sqrt(det P) = 1 / sqrt((4 + 8 c)(4 + 2 c)). A pair with camera 4 (r = 5,
//    u_perp = (-1, 0)) has det J = c^2 + 24 c + 16, about a sixteenth, and a
//    longer mean range: (0, 1) is the least error.
TEST_F(FoaTest, SolveUsesThePluginMetric) {
  const Outcome outcome = Run({"solve", "--plugin", kExample, "--metric", "long-range-penalty",
                               kScene, "--assigner", "exact", "--objective", "min-error"});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_TRUE(outcome.err.empty()) << outcome.err;
  const nlohmann::json json = outcome.Json();
  const double s = foa::Sensor::kDefaultBearingSigma;
  const double c = 1.0 / (25 * s * s);
  const double penalty = 1.0 + std::sqrt(5.0) / 10.0;
  ASSERT_EQ(json["num_tracks"], 2);
  EXPECT_EQ(json["tracks"][0]["sensors"], nlohmann::json({0, 1}));
  EXPECT_NEAR(json["tracks"][0]["error"].get<double>(),
              penalty / std::sqrt((4 + 8 * c) * (4 + 2 * c)), 1e-15);
  EXPECT_EQ(json["tracks"][1]["sensors"], nlohmann::json({2, 3}));
  EXPECT_NEAR(json["tracks"][1]["error"].get<double>(), 6.25 * s * s * penalty, 1e-15);
}

// explicit_small.json in id order: tracks 0 = (0, 1) -> 0 and 1 = (2, 3) -> 1
// fit, the other three meet them; total 1.0 + 1.5. The plugin's own figure,
// the 3 skipped, comes last in stats.
TEST_F(FoaTest, SolveUsesThePluginAssigner) {
  const Outcome outcome =
      Run({"solve", kExplicit, "--assigner", "first-fit", "--plugin", kExample});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const nlohmann::json json = outcome.Json();
  EXPECT_EQ(json["assigner"], "first-fit");
  EXPECT_EQ(json["num_tracks"], 2);
  EXPECT_EQ(json["total_error"], 2.5);
  EXPECT_EQ(json["untracked_targets"], nlohmann::json({2}));
  EXPECT_EQ(json["stats"]["skipped"], 3);
  EXPECT_NE(outcome.out.find("\"num_candidates\": 5,\n    \"skipped\": 3\n  }"), std::string::npos)
      << outcome.out;
}

// The test plugin's "nothing" echoes its parameter as its figure.
TEST_F(FoaTest, ParamReachesAPluginAssignerAndItsFigureTheOutput) {
  const Outcome outcome = Run({"solve", kExplicit, "--plugin", kAssignerOnly, "--assigner",
                               "nothing", "--param", "echo=2.5"});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(outcome.Json()["num_tracks"], 0);
  EXPECT_EQ(outcome.Json()["stats"]["echo"], 2.5);
  const Outcome refused = Run({"solve", kExplicit, "--plugin", kAssignerOnly, "--assigner",
                               "nothing", "--param", "echo=-1"});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.err, "command line: --param echo: assigner 'nothing': echo must be >= 0\n");
  const Outcome listing = Run({"assigners", "--plugin", kAssignerOnly});
  EXPECT_NE(listing.out.find("nothing\n"), std::string::npos) << listing.out;
  EXPECT_NE(listing.out.find("    --param echo=X: >= 0: the figure echo (default 0)\n"),
            std::string::npos)
      << listing.out;
}

// scene_small.json: target 1 is seen by cameras 2 and 3 only, 4 m apart, so
// inverse-baseline rates its one candidate 1/4 m^-1.
TEST_F(FoaTest, APluginOfMetricsAloneServesTheCommands) {
  const Outcome listing = Run({"metrics", "--plugin", kMetricOnly});
  ASSERT_EQ(listing.exit_code, 0) << listing.err;
  EXPECT_NE(listing.out.find("inverse-baseline\n    1 / baseline"), std::string::npos)
      << listing.out;
  const Outcome solved =
      Run({"solve", kScene, "--plugin", kMetricOnly, "--metric", "inverse-baseline"});
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  const nlohmann::json json = solved.Json();
  EXPECT_EQ(json["metric"], "inverse-baseline");
  ASSERT_EQ(json["num_tracks"], 2);
  EXPECT_EQ(json["tracks"][1]["sensors"], nlohmann::json({2, 3}));
  EXPECT_EQ(json["tracks"][1]["error"], 0.25);
}

TEST_F(FoaTest, ExperimentsRunThePluginAssigner) {
  const Outcome outcome = Run({"experiment", "line", "--steps", "20", "--json", "--strategies",
                               "static,first-fit", "--plugin", kExample});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const nlohmann::json strategies = outcome.Json()["strategies"];
  EXPECT_TRUE(strategies.contains("first-fit"));
  EXPECT_GE(strategies["first-fit"]["mse"].get<double>(), 0.0);
}

TEST_F(FoaTest, ListingsShowThePluginNamesOnlyWithThePlugin) {
  const Outcome metrics = Run({"metrics", "--plugin", kExample});
  ASSERT_EQ(metrics.exit_code, 0) << metrics.err;
  EXPECT_NE(metrics.out.find("long-range-penalty\n    sqrt det P"), std::string::npos)
      << metrics.out;
  EXPECT_NE(metrics.out.find("posterior-det\n"), std::string::npos) << "the built-ins stay";
  EXPECT_EQ(Run({"metrics"}).out.find("long-range-penalty"), std::string::npos);

  const Outcome assigners = Run({"assigners", "--plugin", kExample});
  ASSERT_EQ(assigners.exit_code, 0) << assigners.err;
  const std::size_t first_fit = assigners.out.find("first-fit\n");
  ASSERT_NE(first_fit, std::string::npos) << assigners.out;
  EXPECT_NE(assigners.out.find("proven ratio: max-tracks: OPT count / ours <= 3", first_fit),
            std::string::npos)
      << assigners.out;
  EXPECT_EQ(Run({"assigners"}).out.find("first-fit"), std::string::npos);
}

TEST_F(FoaTest, ThePluginLogsAtTheCommandLinesLevel) {
  const Outcome quiet = Run({"metrics", "--plugin", kExample});
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
  const Outcome chatty = Run({"--log-level", "debug", "metrics", "--plugin", kExample});
  EXPECT_EQ(chatty.exit_code, 0);
  EXPECT_NE(chatty.err.find("example plugin: registered metric long-range-penalty"),
            std::string::npos)
      << chatty.err;
}

TEST_F(FoaTest, WithoutThePluginItsNamesAreUnknown) {
  ExpectBadInput({"solve", kScene, "--metric", "long-range-penalty"}, "command line", "--metric",
                 "unknown metric 'long-range-penalty'");
}

TEST_F(FoaTest, EveryCommandRefusesAMissingPlugin) {
  const std::string missing = PathOf("libabsent.so");
  for (const std::vector<std::string>& command : {std::vector<std::string>{"solve", kExplicit},
                                                  {"metrics"},
                                                  {"assigners"},
                                                  {"experiment", "line", "--steps", "2"}}) {
    std::vector<std::string> arguments = command;
    arguments.insert(arguments.end(), {"--plugin", missing});
    ExpectBadInput(arguments, missing, "--plugin", "no such file");
  }
}

TEST_F(FoaTest, RefusesAFileThatIsNotASharedLibrary) {
  ExpectBadInput({"metrics", "--plugin", kScene}, kScene, "--plugin",
                 "cannot load it as a shared library");
}

TEST_F(FoaTest, RefusesALibraryWithoutTheEntryPoint) {
  ExpectBadInput({"metrics", "--plugin", kMisspeltEntryPoint}, kMisspeltEntryPoint, "--plugin",
                 "exports no function foa_register_plugin");
}

TEST_F(FoaTest, RefusesAPluginOfAnotherAbiVersionNamingBoth) {
  ExpectBadInput(
      {"solve", kExplicit, "--plugin", kWrongVersion}, kWrongVersion, "--plugin",
      "built against foa plugin ABI version " + std::to_string(foa::kPluginAbiVersion + 1) +
          ", but this foa has plugin ABI version " + std::to_string(foa::kPluginAbiVersion));
}

TEST_F(FoaTest, RefusesAPluginLoadedTwice) {
  ExpectBadInput({"metrics", "--plugin", kExample, "--plugin", kExample}, kExample, "--plugin",
                 "registration failed: metric 'long-range-penalty' is registered already");
}

TEST_F(FoaTest, ABadPluginWritesNoOutputFile) {
  const Outcome outcome =
      Run({"solve", kExplicit, "--out", PathOf("result.json"), "--plugin", kWrongVersion});
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_TRUE(Entries().empty());
}

TEST_F(FoaTest, EveryCommandDocumentsPlugin) {
  for (const char* command : {"solve", "metrics", "assigners"}) {
    const Outcome help = Run({command, "--help"});
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("--plugin LIB"), std::string::npos) << command << ": " << help.out;
  }
}

TEST_F(FoaTest, PluginNeedsAValue) {
  ExpectBadInput({"metrics", "--plugin"}, "command line", "--plugin", "");
}

}  // namespace
