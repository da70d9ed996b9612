// Tests of campaigns (foa/simulation/campaign.h): a cell is the run it
// names, the outputs do not depend on the threads or on resuming, failures
// stay in their cells, and the summary's statistics are the closed forms.
#include "foa/simulation/campaign.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/input_error.h"
#include "foa/plugins/builtins.h"
#include "foa/registry.h"
#include "foa/simulation/campaign_statistics.h"
#include "foa/simulation/demo.h"
#include "foa/simulation/demo_scenario.h"
#include "scratch_directory.h"

namespace foa::simulation {
namespace {

namespace fs = std::filesystem;

CampaignFile Parse(const std::string& text) { return ParseCampaignFile(text, "c.yaml", "."); }

// Six short demo cells: two thresholds x three seeds.
CampaignFile SmallDemo(const std::string& thresholds = "[0.3, 1]") {
  return Parse(
      "base: demo\n"
      "strategies: [greedy, 2-local]\n"
      "grid:\n"
      "  threshold: " +
      thresholds +
      "\n"
      "  steps: [8]\n"
      "  filter.particles: [100]\n"
      "  seed: {from: 1, count: 3}\n");
}

// cells.csv without its last column, the seconds.
std::string WithoutSeconds(const std::string& csv) {
  std::string out, line;
  for (char c : csv) {
    if (c != '\n') {
      line += c;
      continue;
    }
    out += line.substr(0, line.rfind(',')) + "\n";
    line.clear();
  }
  return out;
}

std::string RunInto(const CampaignFile& campaign, const fs::path& out, int threads,
                    bool resume = false, CampaignResult* result = nullptr) {
  CampaignOptions options;
  options.out_directory = out.string();
  options.num_threads = threads;
  options.resume = resume;
  CampaignResult run = RunCampaign(campaign, options);
  const OutputFolder folder = CampaignOutputs(campaign, run.cells);
  folder.Write(out.string());
  if (result != nullptr) *result = run;
  return folder.contents("summary.json") + WithoutSeconds(folder.contents("cells.csv"));
}

TEST(RunCampaignCell, IsTheDemoRunItsScenarioNames) {
  const CampaignFile campaign = SmallDemo();
  const CellResult cell = RunCampaignCell(campaign, 4);
  ASSERT_TRUE(cell.error.empty()) << cell.error;
  EXPECT_EQ(cell.values, (std::vector<std::string>{"1", "8", "100", "2"}));

  DemoScenario scenario = ParseDemoScenario(campaign.CellScenarioText(4), "cell");
  scenario.strategies = {"greedy", "2-local"};
  scenario.strategy_lines.clear();
  const DemoResult demo = RunDemo(scenario);
  ASSERT_EQ(cell.strategies, (std::vector<std::string>{"greedy", "2-local"}));
  for (std::size_t s = 0; s < 2; ++s) {
    const DemoStrategySummary& summary = demo.strategies[s];
    EXPECT_EQ(cell.figures[s],
              (std::vector<double>{summary.mean_valid_tracks, summary.mean_greedy_tracks,
                                   summary.mean_candidates, summary.rmse,
                                   static_cast<double>(summary.untracked_target_steps),
                                   static_cast<double>(summary.weight_collapses),
                                   static_cast<double>(summary.reassignments)}));
  }
}

TEST(RunCampaign, TheOutputsDoNotDependOnTheThreads) {
  const test_support::ScratchDirectory scratch;
  const CampaignFile campaign = SmallDemo();
  CampaignResult one;
  const std::string serial = RunInto(campaign, scratch.path() / "one", 1, false, &one);
  EXPECT_EQ(serial, RunInto(campaign, scratch.path() / "two", 2));
  EXPECT_EQ(one.cells.size(), 6u);
  EXPECT_EQ(one.failed, 0);
  EXPECT_EQ(one.processes, 1);
  // One file a cell.
  for (const char* name : {"0000000.json", "0000005.json"}) {
    EXPECT_TRUE(fs::exists(scratch.path() / "two" / "cells" / name)) << name;
  }
}

TEST(RunCampaign, AFailingCellIsRecordedAndTheOthersRun) {
  const test_support::ScratchDirectory scratch;
  const CampaignFile campaign = SmallDemo("[-1, 0.3]");
  CampaignResult result;
  RunInto(campaign, scratch.path() / "out", 2, false, &result);
  EXPECT_EQ(result.failed, 3);
  for (const CellResult& cell : result.cells) {
    if (cell.values[0] == "-1") {
      EXPECT_EQ(cell.error.rfind("/threshold: ", 0), 0u) << cell.error;
      EXPECT_TRUE(cell.strategies.empty());
    } else {
      EXPECT_TRUE(cell.error.empty()) << cell.error;
      EXPECT_EQ(cell.strategies.size(), 2u);
    }
  }
  const nlohmann::json summary = nlohmann::json::parse(CampaignSummaryJson(campaign, result.cells));
  EXPECT_EQ(summary["failed_cells"], 3);
  EXPECT_EQ(summary["points"][0]["failed"], 3);
  EXPECT_EQ(summary["points"][0]["strategies"]["greedy"]["rmse"]["n"], 0);
  EXPECT_TRUE(summary["points"][0]["strategies"]["greedy"]["rmse"]["mean"].is_null());
  EXPECT_EQ(summary["points"][1]["strategies"]["greedy"]["rmse"]["n"], 3);
  // The failed cell's row: no strategy, no figures, its message.
  const std::string csv = CampaignCellsCsv(campaign, result.cells);
  const std::string row =
      csv.substr(csv.find("\n0,") + 1, csv.find('\n', csv.find("\n0,") + 1) - csv.find("\n0,") - 1);
  EXPECT_EQ(row.rfind("0,-1,8,100,1,,,,,,,,,\"/threshold: ", 0), 0u) << row;
}

TEST(RunCampaign, ResumingGivesTheSameOutputs) {
  const test_support::ScratchDirectory scratch;
  const CampaignFile campaign = SmallDemo();
  const std::string whole = RunInto(campaign, scratch.path() / "whole", 1);
  // An interrupted run: two cells' files of six.
  const fs::path part = scratch.path() / "part";
  fs::create_directories(part / "cells");
  for (const char* name : {"0000001.json", "0000004.json"}) {
    fs::copy_file(scratch.path() / "whole" / "cells" / name, part / "cells" / name);
  }
  CampaignResult resumed;
  EXPECT_EQ(whole, RunInto(campaign, part, 2, /*resume=*/true, &resumed));
  EXPECT_EQ(resumed.resumed, 2);
  // Resuming a finished campaign runs nothing and writes the same.
  EXPECT_EQ(whole, RunInto(campaign, part, 1, /*resume=*/true, &resumed));
  EXPECT_EQ(resumed.resumed, 6);
}

TEST(RunCampaign, RefusesAnOutHoldingCellsUnlessResumingTheSameCampaign) {
  const test_support::ScratchDirectory scratch;
  const fs::path out = scratch.path() / "out";
  RunInto(SmallDemo(), out, 1);
  CampaignOptions options;
  options.out_directory = out.string();
  try {
    RunCampaign(SmallDemo(), options);
    ADD_FAILURE() << "ran over another run's cells";
  } catch (const InputError& error) {
    EXPECT_EQ(error.location(), "--out");
    EXPECT_NE(error.message().find("--resume"), std::string::npos) << error.message();
  }
  options.resume = true;
  try {
    RunCampaign(SmallDemo("[0.3, 2]"), options);
    ADD_FAILURE() << "resumed another campaign";
  } catch (const InputError& error) {
    EXPECT_EQ(error.location(), "/campaign");
  }
}

TEST(RunCampaign, AnUnknownStrategyFailsBeforeAnyCell) {
  const test_support::ScratchDirectory scratch;
  const CampaignFile campaign =
      Parse("base: demo\nstrategies: [greedy, no-such]\ngrid:\n  steps: [3]\n");
  CampaignOptions options;
  options.out_directory = (scratch.path() / "out").string();
  try {
    RunCampaign(campaign, options);
    ADD_FAILURE() << "ran";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "c.yaml: /strategies/1: unknown strategy 'no-such' (see `foa assigners`)");
  }
  EXPECT_FALSE(fs::exists(scratch.path() / "out"));
  // The base scenario's own names too, when the campaign does not name
  // the strategies.
  const std::string base = (scratch.path() / "base.yaml").string();
  std::ofstream(base) << "metric: no-such-metric\nscatter_cameras: {count: 4}\n"
                         "scatter_targets: {count: 2}\n";
  try {
    RunCampaign(ParseCampaignFile("base: demo\nscenario: base.yaml\ngrid:\n  steps: [3]\n",
                                  "c.yaml", scratch.path().string()),
                options);
    ADD_FAILURE() << "ran";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), base);
    EXPECT_EQ(error.location(), "/metric");
  }
  EXPECT_FALSE(fs::exists(scratch.path() / "out"));
}

// An assigner that throws, as a broken plugin might.
class ThrowingAssigner : public Assigner {
 public:
  AssignerTraits traits() const override {
    AssignerTraits traits;
    traits.supports_max_tracks = true;
    traits.summary = "throws (test)";
    return traits;
  }

 protected:
  std::vector<int> Assign(const AssignmentProblem&, AssignmentResult*) const override {
    throw std::runtime_error("the plugin broke");
  }
};

TEST(RunCampaign, AStrategyThatThrowsFailsItsCellsAndTheCampaignEnds) {
  MetricRegistry metrics;
  AssignerRegistry assigners;
  plugins::RegisterBuiltins(metrics, assigners);
  assigners.Register("throws", "throws (test)", {},
                     [](const Parameters&, std::string*) -> std::unique_ptr<Assigner> {
                       return std::make_unique<ThrowingAssigner>();
                     });
  const test_support::ScratchDirectory scratch;
  const CampaignFile campaign = Parse(
      "base: demo\nstrategies: [greedy, throws]\ngrid:\n  steps: [3]\n"
      "  filter.particles: [50]\n  seed: {from: 1, count: 2}\n");
  CampaignOptions options;
  options.out_directory = (scratch.path() / "out").string();
  options.num_threads = 2;
  options.registries = {&metrics, &assigners};
  const CampaignResult result = RunCampaign(campaign, options);
  ASSERT_EQ(result.cells.size(), 2u);
  EXPECT_EQ(result.failed, 2);
  for (const CellResult& cell : result.cells) {
    EXPECT_NE(cell.error.find("the plugin broke"), std::string::npos) << cell.error;
  }
}

// Hand-made results of a 2 x 3 line campaign, so the summary can be
// checked against the closed forms.
TEST(CampaignSummaryJson, GivesMeansIntervalsAndPairedDifferences) {
  const CampaignFile campaign = Parse(
      "base: line\nstrategies: [static, greedy]\ngrid:\n  steps: [10, 20]\n"
      "  seed: {from: 1, count: 3}\n");
  std::vector<CellResult> cells;
  // mse of static 4, 6, 11 and of greedy 3, 4, 5 at steps 10: differences
  // -1, -2, -6 (mean -3, variance 7); relative -25%, -33.3%, -54.5%.
  const double static_mse[] = {4, 6, 11, 2, 2, 2};
  const double greedy_mse[] = {3, 4, 5, 1, 1, 1};
  for (long long c = 0; c < 6; ++c) {
    CellResult cell;
    cell.cell = c;
    cell.values = campaign.CellValues(c);
    cell.strategies = {"static", "greedy"};
    cell.figures = {{static_mse[c], 1, 0, 0}, {greedy_mse[c], 1, 0, 0}};
    cells.push_back(cell);
  }
  cells[5].error = "a plugin threw";
  cells[5].strategies.clear();
  cells[5].figures.clear();
  const nlohmann::json summary = nlohmann::json::parse(CampaignSummaryJson(campaign, cells));
  EXPECT_EQ(summary["cells"], 6);
  EXPECT_EQ(summary["failed_cells"], 1);
  EXPECT_EQ(summary["figures"][0], "mse");
  ASSERT_EQ(summary["points"].size(), 2u);
  const nlohmann::json& first = summary["points"][0];
  EXPECT_EQ(first["values"]["steps"], 10);
  EXPECT_EQ(first["cells"], 3);
  const nlohmann::json& greedy = first["strategies"]["greedy"]["mse"];
  EXPECT_EQ(greedy["n"], 3);
  EXPECT_DOUBLE_EQ(greedy["mean"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(greedy["sd"].get<double>(), 1.0);
  const double t = 0.95 / std::sqrt(2 * 0.975 * 0.025);  // t(0.975, 2), closed form
  EXPECT_NEAR(greedy["ci95"][0].get<double>(), 4.0 - t / std::sqrt(3.0), 1e-12);
  const nlohmann::json& difference = first["differences"]["greedy - static"]["mse"];
  EXPECT_DOUBLE_EQ(difference["mean"].get<double>(), -3.0);
  EXPECT_DOUBLE_EQ(difference["sd"].get<double>(), std::sqrt(7.0));
  EXPECT_NEAR(difference["ci95"][1].get<double>(), -3.0 + t * std::sqrt(7.0 / 3.0), 1e-12);
  EXPECT_NEAR(difference["percent"]["mean"].get<double>(),
              (-25.0 - 100.0 / 3.0 - 600.0 / 11.0) / 3.0, 1e-12);
  // A figure that is 0 for the first strategy has no relative difference.
  EXPECT_TRUE(first["differences"]["greedy - static"]["fallbacks"]["percent"].is_null());
  // The second point: two cells, one failed.
  const nlohmann::json& second = summary["points"][1];
  EXPECT_EQ(second["failed"], 1);
  EXPECT_EQ(second["strategies"]["static"]["mse"]["n"], 2);
  EXPECT_DOUBLE_EQ(second["strategies"]["static"]["mse"]["sd"].get<double>(), 0.0);
}

TEST(CampaignOutputs, PlotsEachFigureAgainstEachAxisOfSeveralValues) {
  const CampaignFile campaign = SmallDemo();
  std::vector<CellResult> cells;
  for (long long c = 0; c < campaign.num_cells(); ++c)
    cells.push_back(RunCampaignCell(campaign, c));
  const OutputFolder out = CampaignOutputs(campaign, cells);
  std::vector<std::string> names = out.names();
  // cells.csv, summary.json, 7 figures x (means, differences) x (png, svg);
  // steps, filter.particles and seed are not plotted.
  EXPECT_EQ(names.size(), 2u + 7 * 2 * 2);
  for (const char* name :
       {"rmse-vs-threshold.png", "mean_valid_tracks-difference-vs-threshold.svg"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
  EXPECT_EQ(out.contents("rmse-vs-threshold.png").substr(1, 3), "PNG");
}

}  // namespace
}  // namespace foa::simulation
