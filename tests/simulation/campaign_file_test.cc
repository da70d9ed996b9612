// Tests of the campaign file (foa/simulation/campaign_file.h,
// docs/campaigns.md): the grid's cells in order, each cell's scenario with
// its values set, and every malformed campaign located at its line and key.
#include "foa/simulation/campaign_file.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "foa/input_error.h"
#include "foa/simulation/demo_scenario.h"
#include "foa/simulation/experiment_scenario.h"

namespace foa::simulation {
namespace {

CampaignFile Parse(const std::string& text) { return ParseCampaignFile(text, "c.yaml", "."); }

// The what() of the InputError that parsing `text` throws ("" when none).
std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(CampaignFile, CellsRunThroughTheGridFirstAxisSlowest) {
  const CampaignFile campaign = Parse(
      "name: gain\n"
      "base: demo\n"
      "strategies: [greedy, 2-local]\n"
      "grid:\n"
      "  threshold: [0.1, 0.30]\n"
      "  seed: {from: 7, count: 3}\n");
  EXPECT_EQ(campaign.name, "gain");
  EXPECT_EQ(campaign.base, CampaignBase::kDemo);
  EXPECT_EQ(campaign.strategies, (std::vector<std::string>{"greedy", "2-local"}));
  ASSERT_EQ(campaign.axes.size(), 2u);
  EXPECT_EQ(campaign.axes[1].values, (std::vector<std::string>{"7", "8", "9"}));
  EXPECT_EQ(campaign.num_cells(), 6);
  EXPECT_EQ(campaign.seed_axis(), 1);
  EXPECT_EQ(campaign.CellValues(0), (std::vector<std::string>{"0.1", "7"}));
  EXPECT_EQ(campaign.CellValues(2), (std::vector<std::string>{"0.1", "9"}));
  // The text as written: "0.30", not 0.3.
  EXPECT_EQ(campaign.CellValues(4), (std::vector<std::string>{"0.30", "8"}));
  EXPECT_EQ(campaign.CellLabel(4), "threshold=0.30, seed=8");
}

TEST(CampaignFile, ACellsScenarioIsTheBaseWithItsValuesSet) {
  const CampaignFile campaign = Parse(
      "base: demo\n"
      "grid:\n"
      "  threshold: [2.5]\n"
      "  scatter_cameras.count: [12]\n"
      "  occluders.0.disc.radius: [3]\n"
      "  seed: {from: 5, count: 1}\n");
  const DemoScenario cell = ParseDemoScenario(campaign.CellScenarioText(0), "cell");
  const DemoScenario base = DefaultDemoScenario();
  EXPECT_EQ(cell.threshold, 2.5);
  EXPECT_EQ(cell.seed, 5u);
  EXPECT_EQ(cell.scene.sensors.size(), 12u);
  ASSERT_EQ(cell.scene.occluders.size(), base.scene.occluders.size());
  ASSERT_TRUE(std::holds_alternative<Disc>(cell.scene.occluders[0]));
  EXPECT_EQ(std::get<Disc>(cell.scene.occluders[0]).radius, 3.0);
  // Everything else is the base's.
  EXPECT_EQ(cell.steps, base.steps);
  EXPECT_EQ(cell.strategies, base.strategies);
  EXPECT_EQ(cell.particles_per_target, base.particles_per_target);
}

TEST(CampaignFile, MissingMapsOnTheWayAreMade) {
  // The line experiment's default is an empty map: `targets` is not there.
  const CampaignFile campaign = Parse(
      "base: line\n"
      "grid:\n"
      "  targets.count: [3]\n"
      "  steps: [40]\n");
  EXPECT_TRUE(campaign.scenario_path.empty());
  const LineScenario cell = ParseLineScenario(campaign.CellScenarioText(0), "cell");
  EXPECT_EQ(cell.num_targets, 3);
  EXPECT_EQ(cell.steps, 40);
}

TEST(CampaignFile, TheFingerprintFollowsWhatTheResultsDependOn) {
  const std::string head = "base: circle\ngrid:\n";
  const CampaignFile a = Parse(head + "  steps: [10, 20]\n");
  EXPECT_EQ(a.Fingerprint(), Parse(head + "  steps: [10, 20]\n").Fingerprint());
  EXPECT_EQ(a.Fingerprint().size(), 16u);
  EXPECT_NE(a.Fingerprint(), Parse(head + "  steps: [10, 30]\n").Fingerprint());
  EXPECT_NE(a.Fingerprint(), Parse("base: line\ngrid:\n  steps: [10, 20]\n").Fingerprint());
  EXPECT_NE(a.Fingerprint(),
            Parse("base: circle\nstrategies: [greedy]\ngrid:\n  steps: [10, 20]\n").Fingerprint());
}

TEST(CampaignFile, AKeyTheBaseDoesNotKnowIsTheCampaignsError) {
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  treshold: [1]\n"),
            "c.yaml:3: /grid/treshold: not a key of the demo scenario: /treshold: unknown field "
            "'treshold' (known: name, steps, seed, dt, threshold, metric, strategies, region, "
            "motion, filter, cameras, scatter_cameras, occluders, targets, scatter_targets)");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  filter.particle: [1]\n"),
            "c.yaml:3: /grid/filter.particle: not a key of the demo scenario: "
            "/filter/particle: unknown field 'particle' (known: particles, initial_sigma, "
            "resampling)");
  EXPECT_EQ(ErrorOf("base: line\ngrid:\n  steps: [5]\n  robots.count: [2]\n"),
            "c.yaml:4: /grid/robots.count: not a key of the line scenario: /robots: unknown "
            "field 'robots' (known: steps, seed, cameras, targets, greedy)");
}

TEST(CampaignFile, AKeyMustNameAScalar) {
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  region: [1]\n"),
            "c.yaml:3: /grid/region: not a scalar of the demo scenario: 'region' is a map, not "
            "a scalar: name one of its fields");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  seed.x: [1]\n"),
            "c.yaml:3: /grid/seed.x: not a scalar of the demo scenario: 'seed' is a scalar: it "
            "has no field 'x'");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  occluders.2.disc.radius: [1]\n"),
            "c.yaml:3: /grid/occluders.2.disc.radius: not a scalar of the demo scenario: "
            "'occluders' is a list of 2 elements: it has no element '2'");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  strategies: [greedy]\n"),
            "c.yaml:3: /grid/strategies: the strategies are the campaign's `strategies:`, not "
            "an axis");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  filter..particles: [1]\n"),
            "c.yaml:3: /grid/filter..particles: a key is field names joined by '.'");
}

TEST(CampaignFile, AMapOrListTheBaseDoesNotSpellOutIsNoScalar) {
  // The line's default scenario is an empty map: cameras.x is its list.
  EXPECT_EQ(ErrorOf("base: line\ngrid:\n  cameras.x: [1]\n"),
            "c.yaml:3: /grid/cameras.x: not a scalar of the line scenario: /cameras/x: must be "
            "a list");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  filter.particles: [100]\n  filter: [x]\n"),
            "c.yaml:4: /grid/filter: overlaps the axis 'filter.particles': one sets a field of "
            "the other");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  strategies.0: [greedy]\n"),
            "c.yaml:3: /grid/strategies.0: the strategies are the campaign's `strategies:`, "
            "not an axis");
}

TEST(CampaignFile, MalformedGridsAndFieldsAreLocated) {
  EXPECT_EQ(ErrorOf("base: demo\ngrid: {}\n"), "c.yaml:2: /grid: the grid needs at least one axis");
  EXPECT_EQ(ErrorOf("base: demo\n"), "c.yaml:1: missing field 'grid'");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  steps: []\n"),
            "c.yaml:3: /grid/steps: an axis needs at least one value");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  steps: [5, 5]\n"),
            "c.yaml:3: /grid/steps/1: the value '5' is given twice");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  steps: [5]\n  steps: [6]\n"),
            "c.yaml:4: /grid/steps: field 'steps' is given twice");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  seed: {from: 1, count: 0}\n"),
            "c.yaml:3: /grid/seed/count: must be in [1, 10000000], got 0");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  seed: {from: 18446744073709551615, count: 2}\n"),
            "c.yaml:3: /grid/seed/count: runs past 18446744073709551615 from "
            "18446744073709551615");
  EXPECT_EQ(ErrorOf("base: demo\ngrid:\n  seed: {from: 1, count: 5000}\n"
                    "  steps: {from: 1, count: 5000}\n"),
            "c.yaml:4: /grid/steps: the grid has more than 10000000 cells");
  EXPECT_EQ(ErrorOf("base: city\ngrid:\n  steps: [5]\n"),
            "c.yaml:1: /base: must be one of demo, line, circle, got 'city'");
  EXPECT_EQ(ErrorOf("base: demo\nstrategy: [greedy]\ngrid:\n  steps: [5]\n"),
            "c.yaml:2: /strategy: unknown field 'strategy' (known: name, base, scenario, "
            "strategies, grid)");
  EXPECT_EQ(ErrorOf("base: demo\nstrategies: [greedy, greedy]\ngrid:\n  steps: [5]\n"),
            "c.yaml:2: /strategies/1: the strategy 'greedy' is given twice");
  EXPECT_EQ(ErrorOf("base: demo\nscenario: no-such.yaml\ngrid:\n  steps: [5]\n"),
            "./no-such.yaml: cannot open: No such file or directory");
}

TEST(CampaignFile, ABadValueIsTheCellsFailureNotTheCampaigns) {
  // -1 is no threshold, but the key is the demo's: the campaign parses, and
  // only the cell's scenario is refused, when it is read.
  const CampaignFile campaign = Parse("base: demo\ngrid:\n  threshold: [-1, 0.3]\n");
  EXPECT_THROW(ParseDemoScenario(campaign.CellScenarioText(0), "cell"), InputError);
  EXPECT_NO_THROW(ParseDemoScenario(campaign.CellScenarioText(1), "cell"));
}

TEST(CampaignFile, TheShippedCampaignsParse) {
  for (const char* name : {"campaign-gain.yaml", "campaign-gain-dense.yaml"}) {
    const CampaignFile campaign = LoadCampaignFile(std::string(FOA_SCENARIOS_DIR) + "/" + name);
    EXPECT_EQ(campaign.seed_axis(), static_cast<int>(campaign.axes.size()) - 1) << name;
    EXPECT_EQ(campaign.strategies, (std::vector<std::string>{"greedy", "2-local"})) << name;
  }
  EXPECT_EQ(
      LoadCampaignFile(std::string(FOA_SCENARIOS_DIR) + "/campaign-gain-dense.yaml").scenario_path,
      std::string(FOA_SCENARIOS_DIR) + "/demo-dense.yaml");
}

}  // namespace
}  // namespace foa::simulation
