// The runtime plugin loader (plugins/loader) and the example plugin
// (plugins/example_plugin) loaded through it: what the plugin registers, its
// metric by hand and through the conformance kit, its assigner through the
// assigner kit, the logger hand-over, plugins of metrics alone and of
// assigners alone, and each way a load is refused.
#include "foa/plugins/loader/plugin_loader.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/error_metric.h"
#include "foa/input_error.h"
#include "foa/logger.h"
#include "foa/plugin_api.h"
#include "foa/plugins/builtins.h"
#include "foa/testing/assigner_conformance.h"
#include "foa/testing/metric_conformance.h"
#include "foa/testing/random_instances.h"
#include "scratch_directory.h"

namespace foa::plugins {
namespace {

const std::string kExample = FOA_EXAMPLE_PLUGIN;
const std::string kWrongVersion = FOA_WRONG_VERSION_PLUGIN;
const std::string kMisspeltEntryPoint = FOA_MISSPELT_ENTRY_POINT_PLUGIN;
const std::string kMetricOnly = FOA_METRIC_ONLY_PLUGIN;
const std::string kAssignerOnly = FOA_ASSIGNER_ONLY_PLUGIN;
const std::string kData = FOA_TEST_DATA_DIR;

struct Registries {
  MetricRegistry metrics;
  AssignerRegistry assigners;
};

// The built-ins, then the example plugin: what `foa --plugin` does.
const Registries& WithExample() {
  static const Registries registries = [] {
    Registries filled;
    RegisterBuiltins(filled.metrics, filled.assigners);
    LoadPlugin(kExample, filled.metrics, filled.assigners);
    return filled;
  }();
  return registries;
}

std::unique_ptr<ErrorMetric> LongRangePenalty() {
  return WithExample().metrics.Create("long-range-penalty");
}

Sensor At(Sensor sensor, double sigma) {
  sensor.sigma = sigma;
  return sensor;
}

double Rate(const ErrorMetric& metric, const Sensor& a, const Sensor& b,
            const TargetBelief& belief) {
  Scene scene;
  scene.sensors = {a, b};
  return PairError(metric, scene, belief, 0, 1);
}

TargetBelief Belief(const Vec2& mean) {
  TargetBelief belief;
  belief.mean = mean;
  return belief;
}

// Loading `path` into fresh registries throws InputError(path, "--plugin",
// a message holding `fragment`) and registers nothing.
void ExpectRefused(const std::string& path, const std::string& fragment) {
  Registries registries;
  try {
    LoadPlugin(path, registries.metrics, registries.assigners);
    ADD_FAILURE() << path << " was loaded";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), path);
    EXPECT_EQ(error.location(), "--plugin");
    EXPECT_NE(error.message().find(fragment), std::string::npos) << error.message();
  }
  EXPECT_TRUE(registries.metrics.names().empty());
  EXPECT_TRUE(registries.assigners.names().empty());
}

TEST(PluginLoaderTest, TheExamplePluginAddsOneMetricAndOneAssignerAfterTheBuiltins) {
  Registries builtins;
  RegisterBuiltins(builtins.metrics, builtins.assigners);
  const Registries& loaded = WithExample();
  EXPECT_TRUE(loaded.metrics.Contains("long-range-penalty"));
  EXPECT_TRUE(loaded.assigners.Contains("first-fit"));
  EXPECT_EQ(loaded.metrics.names().size(), builtins.metrics.names().size() + 1);
  EXPECT_EQ(loaded.assigners.names().size(), builtins.assigners.names().size() + 1);
  EXPECT_NE(loaded.metrics.description("long-range-penalty").find("example plugin"),
            std::string::npos);
}

// Sensors 4 m apart: 1 / 4 m^-1 for any target.
TEST(PluginLoaderTest, APluginOfMetricsAloneRegistersNoAssigner) {
  Registries registries;
  LoadPlugin(kMetricOnly, registries.metrics, registries.assigners);
  EXPECT_EQ(registries.metrics.names(), std::vector<std::string>({"inverse-baseline"}));
  EXPECT_TRUE(registries.assigners.names().empty());
  const std::unique_ptr<ErrorMetric> metric = registries.metrics.Create("inverse-baseline");
  EXPECT_EQ(Rate(*metric, Sensor::Range({0, 0}), Sensor::Range({4, 0}), Belief({2, 2})), 0.25);
}

TEST(PluginLoaderTest, APluginOfAssignersAloneRegistersNoMetric) {
  Registries registries;
  LoadPlugin(kAssignerOnly, registries.metrics, registries.assigners);
  EXPECT_TRUE(registries.metrics.names().empty());
  EXPECT_EQ(registries.assigners.names(), std::vector<std::string>({"nothing"}));
  // Its declared parameter reaches its factory, and comes back as a figure.
  const CandidateSet candidates(2, 1, {{0, 1, 0, 1.0}});
  const AssignmentResult result =
      registries.assigners.Create("nothing", {{"echo", 2.5}})->Solve({.candidates = candidates});
  EXPECT_EQ(result.num_tracks, 0);
  EXPECT_EQ(result.stats.figures.Real("echo"), 2.5);
  EXPECT_THROW(registries.assigners.Create("nothing", {{"echo", -1.0}}), InputError);
}

TEST(PluginLoaderTest, APathRelativeToTheWorkingDirectoryLoads) {
  const std::filesystem::path previous = std::filesystem::current_path();
  const std::filesystem::path example(kExample);
  std::filesystem::current_path(example.parent_path());
  Registries registries;
  EXPECT_NO_THROW(
      LoadPlugin(example.filename().string(), registries.metrics, registries.assigners));
  std::filesystem::current_path(previous);
  EXPECT_TRUE(registries.metrics.Contains("long-range-penalty"));
}

// Sensors 4 m apart on the x axis, the target at (2, 2): the lines of sight
// meet at 90 degrees and r_a = r_b = sqrt(8), so the penalty factor is
// 1 + sqrt(8) / 10 (L = 10 m).
//  * ranges, sigma 1: I_a + I_b = u_a u_a^T + u_b u_b^T = Id for u = (+-1, 1) / sqrt(2),
//    so P = Id and sqrt(det P) = 1;
//  * bearings, sigma 0.01: I_a + I_b = Id / (sigma^2 r^2) = 1250 Id, so
//    sqrt(det P) = 8e-4 (bearing-gdop's sigma^2 r_a r_b / |sin 90|);
//  * the same bearings with a prior 8e-4 Id: J = 1250 Id + 1250 Id, P = 4e-4 Id,
//    sqrt(det P) = 4e-4.
TEST(ExamplePluginTest, LongRangePenaltyByHand) {
  const std::unique_ptr<ErrorMetric> metric = LongRangePenalty();
  const double factor = 1.0 + std::sqrt(8.0) / 10.0;
  const Sensor range_a = At(Sensor::Range({0, 0}), 1.0), range_b = At(Sensor::Range({4, 0}), 1.0);
  const Sensor camera_a = At(Sensor::Bearing({0, 0}), 0.01);
  const Sensor camera_b = At(Sensor::Bearing({4, 0}), 0.01);
  TargetBelief target = Belief({2, 2});
  EXPECT_NEAR(Rate(*metric, range_a, range_b, target), factor, 1e-12);
  EXPECT_NEAR(Rate(*metric, camera_a, camera_b, target), 8e-4 * factor, 1e-15);
  target.covariance = 8e-4 * Mat2::Identity();
  EXPECT_NEAR(Rate(*metric, camera_a, camera_b, target), 4e-4 * factor, 1e-15);
}

TEST(ExamplePluginTest, LongRangePenaltyIsInfiniteWhereThePairCannotFixThePosition) {
  const std::unique_ptr<ErrorMetric> metric = LongRangePenalty();
  const Sensor a = Sensor::Range({0, 0}), b = Sensor::Range({4, 0});
  // The target at a sensor; on the baseline (parallel lines of sight).
  for (const Vec2& mean : {Vec2(0, 0), Vec2(2, 0), Vec2(7, 0)}) {
    const double error = Rate(*metric, a, b, Belief(mean));
    EXPECT_TRUE(std::isinf(error) && error > 0) << mean.transpose() << ": " << error;
  }
}

// Scaling the whole geometry by s keeps the 90 degree angle, so the range
// pair's sqrt(det P) stays 1 (range-gdop is flat) and only the penalty grows:
// E(s) = 1 + s sqrt(8) / 10.
TEST(ExamplePluginTest, RangePairsGetWorseWithDistanceThroughThePenaltyAlone) {
  const std::unique_ptr<ErrorMetric> metric = LongRangePenalty();
  std::vector<testing::PairGeometry> best_to_worst;
  for (double s : {1.0, 2.0, 4.0, 8.0}) {
    best_to_worst.push_back(
        {Sensor::Range({0, 0}), Sensor::Range({4 * s, 0}), Belief({2 * s, 2 * s})});
    const testing::PairGeometry& last = best_to_worst.back();
    EXPECT_NEAR(Rate(*metric, last.a, last.b, last.belief), 1.0 + s * std::sqrt(8.0) / 10.0, 1e-12)
        << "s = " << s;
  }
  testing::ExpectErrorGrowsAsGeometryWorsens(*metric, best_to_worst);
}

TEST(ExamplePluginTest, LongRangePenaltyPassesTheMetricConformanceKit) {
  const std::unique_ptr<ErrorMetric> metric = LongRangePenalty();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const testing::MetricConformanceCase instance =
        testing::RandomMetricConformanceCase(12, 8, seed);
    testing::ExpectMetricConformance(*metric, instance.scene, instance.beliefs);
  }
}

TEST(ExamplePluginTest, FirstFitPassesTheAssignerConformanceKit) {
  const std::unique_ptr<Assigner> assigner = WithExample().assigners.Create("first-fit");
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CandidateSet candidates =
        testing::RandomCandidates(5 + static_cast<int>(seed % 4), 2 + static_cast<int>(seed % 3),
                                  0.15 + 0.1 * static_cast<double>(seed % 3), seed);
    for (Objective objective : {Objective::kMaxTracks, Objective::kMinError}) {
      testing::ExpectAssignerConformance(*assigner,
                                         {.candidates = candidates, .objective = objective});
    }
  }
}

// The candidates of tests/data/explicit_small.json. In id order, 0 = (0, 1)
// -> 0 and 1 = (2, 3) -> 1 fit; 2, 3 and 4 each meet one of them, so 3 are
// skipped. From the warm start {2} = (1, 2) -> 2, every other candidate
// meets it: 0 and 4 on sensor 1, 1 on sensor 2, 3 on target 2, so 4 are.
TEST(ExamplePluginTest, FirstFitKeepsTheWarmStartThenTakesCandidatesInIdOrder) {
  const CandidateSet candidates(
      4, 3, {{0, 1, 0, 1.0}, {2, 3, 1, 1.5}, {1, 2, 2, 0.25}, {0, 3, 2, 0.75}, {1, 3, 0, 2.0}});
  const std::unique_ptr<Assigner> assigner = WithExample().assigners.Create("first-fit");
  const AssignmentResult cold = assigner->Solve({.candidates = candidates});
  EXPECT_EQ(cold.track_ids, std::vector<int>({0, 1}));
  EXPECT_EQ(cold.stats.figures.Integer("skipped"), 3);
  const AssignmentResult warm = assigner->Solve({.candidates = candidates, .initial = {2}});
  EXPECT_EQ(warm.track_ids, std::vector<int>({2}));
  EXPECT_EQ(warm.stats.figures.Integer("skipped"), 4);
}

// The plugin carries its own copy of foa::core; the entry point hands it the
// host's logger, so its debug message reaches the host's sink.
TEST(PluginLoaderTest, ThePluginLogsThroughTheHostLogger) {
  const std::shared_ptr<spdlog::logger> previous = logger();
  const auto sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(16);
  auto captured = std::make_shared<spdlog::logger>("foa", sink);
  captured->set_level(spdlog::level::debug);
  SetLogger(captured);
  Registries registries;
  LoadPlugin(kExample, registries.metrics, registries.assigners);
  SetLogger(previous);
  bool plugin_logged = false;
  for (const std::string& line : sink->last_formatted()) {
    plugin_logged = plugin_logged || line.find("example plugin: registered") != std::string::npos;
  }
  EXPECT_TRUE(plugin_logged);
}

TEST(PluginLoaderTest, RefusesAMissingFile) {
  ExpectRefused(kData + "/no_such_plugin.so", "no such file");
}

TEST(PluginLoaderTest, RefusesADirectory) { ExpectRefused(kData, "is a directory"); }

// dlopen would block on a FIFO until something writes to it, and read a
// device without end: only a regular file is opened.
TEST(PluginLoaderTest, RefusesAFifoAndADeviceWithoutOpeningThem) {
  const test_support::ScratchDirectory scratch;
  const std::string fifo = scratch.PathOf("plugin.so");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectRefused(fifo, "is not a regular file, so not a shared library");
  ExpectRefused("/dev/zero", "is not a regular file, so not a shared library");
}

TEST(PluginLoaderTest, RefusesAFileThatIsNotASharedLibrary) {
  const std::string path = kData + "/scene_small.json";
  ExpectRefused(path, "cannot load it as a shared library: ");
  // The dynamic loader's reason follows, without the path a second time.
  Registries registries;
  try {
    LoadPlugin(path, registries.metrics, registries.assigners);
  } catch (const InputError& error) {
    EXPECT_EQ(error.message().find(path), std::string::npos) << error.message();
  }
}

TEST(PluginLoaderTest, RefusesALibraryWithoutTheEntryPoint) {
  ExpectRefused(kMisspeltEntryPoint, "exports no function foa_register_plugin");
}

TEST(PluginLoaderTest, RefusesAPluginOfAnotherAbiVersionNamingBoth) {
  ExpectRefused(kWrongVersion,
                "built against foa plugin ABI version " + std::to_string(kPluginAbiVersion + 1) +
                    ", but this foa has plugin ABI version " + std::to_string(kPluginAbiVersion));
}

TEST(PluginLoaderTest, ANameRegisteredAlreadyFailsTheRegistration) {
  Registries registries;
  LoadPlugin(kExample, registries.metrics, registries.assigners);
  try {
    LoadPlugin(kExample, registries.metrics, registries.assigners);
    ADD_FAILURE() << "loaded twice";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), kExample);
    EXPECT_EQ(error.location(), "--plugin");
    EXPECT_EQ(error.message(),
              "registration failed: metric 'long-range-penalty' is registered already");
  }
  // The first load's names are still there, and still work.
  EXPECT_NE(registries.metrics.Create("long-range-penalty"), nullptr);
}

}  // namespace
}  // namespace foa::plugins
