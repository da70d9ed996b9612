// Loads the plugin named on the command line into registries of the
// built-ins, as `foa --plugin` does, and runs the conformance kits on every
// metric and assigner it adds: how run.sh runs the plugins of
// docs/plugins.md.
//
//   plugin_host path/to/libplugin.so
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "foa/plugins/builtins.h"
#include "foa/plugins/loader/plugin_loader.h"
#include "foa/testing/assigner_conformance.h"
#include "foa/testing/metric_conformance.h"
#include "foa/testing/random_instances.h"

namespace {

std::string plugin_path;

// The names in `after` that `before` lacks.
std::vector<std::string> Added(const std::vector<std::string>& before,
                               const std::vector<std::string>& after) {
  std::vector<std::string> added;
  for (const std::string& name : after) {
    if (std::find(before.begin(), before.end(), name) == before.end()) added.push_back(name);
  }
  return added;
}

class PluginTest : public ::testing::Test {
 protected:
  void SetUp() override {
    foa::plugins::RegisterBuiltins(metrics_, assigners_);
    const std::vector<std::string> metrics_before = metrics_.names();
    const std::vector<std::string> assigners_before = assigners_.names();
    foa::plugins::LoadPlugin(plugin_path, metrics_, assigners_);
    added_metrics_ = Added(metrics_before, metrics_.names());
    added_assigners_ = Added(assigners_before, assigners_.names());
  }

  foa::MetricRegistry metrics_;
  foa::AssignerRegistry assigners_;
  std::vector<std::string> added_metrics_;
  std::vector<std::string> added_assigners_;
};

TEST_F(PluginTest, AddsAMetricOrAnAssigner) {
  EXPECT_FALSE(added_metrics_.empty() && added_assigners_.empty());
}

TEST_F(PluginTest, ItsMetricsConform) {
  for (const std::string& name : added_metrics_) {
    SCOPED_TRACE("metric " + name);
    const foa::testing::MetricConformanceCase instance =
        foa::testing::RandomMetricConformanceCase(12, 8, /*seed=*/1);
    foa::testing::ExpectMetricConformance(*metrics_.Create(name), instance.scene, instance.beliefs);
  }
}

TEST_F(PluginTest, ItsAssignersConform) {
  for (const std::string& name : added_assigners_) {
    const std::unique_ptr<foa::Assigner> assigner = assigners_.Create(name);
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      SCOPED_TRACE("assigner " + name + ", seed " + std::to_string(seed));
      const foa::CandidateSet candidates = foa::testing::RandomCandidates(8, 4, 0.3, seed);
      for (foa::Objective objective : {foa::Objective::kMaxTracks, foa::Objective::kMinError}) {
        foa::testing::ExpectAssignerConformance(*assigner,
                                                {.candidates = candidates, .objective = objective});
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: plugin_host PLUGIN\n");
    return 2;
  }
  plugin_path = argv[1];
  return RUN_ALL_TESTS();
}
