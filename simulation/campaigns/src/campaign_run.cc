// Running a campaign (campaign.h): one cell, its file, and the queue that
// shares the cells among threads and MPI ranks.
#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "foa/assigner.h"
#include "foa/check.h"
#include "foa/input_error.h"
#include "foa/io/text_file.h"
#include "foa/plugins/builtins.h"
#include "foa/simulation/campaign.h"
#include "foa/simulation/circle_experiment.h"
#include "foa/simulation/demo.h"
#include "foa/simulation/experiment_scenario.h"
#include "foa/simulation/line_experiment.h"
#include "internal/mpi_world.h"

namespace foa::simulation {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::vector<double> DemoFigures(const DemoStrategySummary& s) {
  return {s.mean_valid_tracks,
          s.mean_greedy_tracks,
          s.mean_candidates,
          s.rmse,
          static_cast<double>(s.untracked_target_steps),
          static_cast<double>(s.weight_collapses),
          static_cast<double>(s.reassignments)};
}

std::vector<double> ExperimentFigures(const StrategyOutcome& s) {
  return {s.statistics.mean, s.statistics.variance, static_cast<double>(s.reassignments),
          static_cast<double>(s.fallbacks)};
}

// `registries` with the built-ins where they name none.
CampaignRegistries Resolved(const CampaignRegistries& registries) {
  return {registries.metrics != nullptr ? registries.metrics : &plugins::Builtins().metrics,
          registries.assigners != nullptr ? registries.assigners : &plugins::Builtins().assigners};
}

// The cell's run, filling `result` (which throws for the cell's failure).
void RunCell(const CampaignFile& campaign, long long cell, const CampaignRegistries& registries,
             CellResult& result) {
  const std::string text = campaign.CellScenarioText(cell);
  const std::string source = "cell " + std::to_string(cell);
  const auto [metrics, assigners] = Resolved(registries);
  if (campaign.base == CampaignBase::kDemo) {
    DemoScenario scenario = ParseDemoScenario(text, source);
    if (!campaign.strategies.empty()) {
      scenario.strategies = campaign.strategies;
      scenario.strategy_lines.clear();
    }
    DemoOptions options;
    options.metrics = metrics;
    options.assigners = assigners;
    const DemoResult run = RunDemo(scenario, options);
    for (const DemoStrategySummary& strategy : run.strategies) {
      result.strategies.push_back(strategy.name);
      result.figures.push_back(DemoFigures(strategy));
    }
    return;
  }
  const StrategyChoice choice{campaign.strategies, assigners, metrics, 0.0};
  const ExperimentResult run =
      campaign.base == CampaignBase::kLine
          ? RunLineExperiment(ParseLineScenario(text, source), {}, choice)
          : RunCircleExperiment(ParseCircleScenario(text, source), {}, choice);
  for (const StrategyOutcome& strategy : run.strategies) {
    result.strategies.push_back(strategy.name);
    result.figures.push_back(ExperimentFigures(strategy));
  }
}

std::string CellFileName(long long cell) {
  std::string digits = std::to_string(cell);
  return std::string(digits.size() < 7 ? 7 - digits.size() : 0, '0') + digits + ".json";
}

// Rank 0's queue: the cells to run, and every result, each written to its
// file as it arrives.
class CellQueue {
 public:
  CellQueue(const CampaignFile& campaign, const CampaignOptions& options,
            std::vector<std::optional<CellResult>> known)
      : campaign_(campaign),
        options_(options),
        cells_dir_((fs::path(options.out_directory) / "cells").string()),
        results_(std::move(known)) {
    std::error_code error;
    fs::create_directories(cells_dir_, error);
    if (error) {
      throw InputError(cells_dir_, "", "cannot create the cells' directory: " + error.message());
    }
    for (long long cell = 0; cell < static_cast<long long>(results_.size()); ++cell) {
      if (results_[static_cast<std::size_t>(cell)]) {
        ++done_;
      } else {
        todo_.push_back(cell);
      }
    }
    resumed_ = done_;
    std::reverse(todo_.begin(), todo_.end());  // taken from the back, in cell order
  }

  long long resumed() const { return resumed_; }

  std::optional<long long> Next() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (todo_.empty()) return std::nullopt;
    const long long cell = todo_.back();
    todo_.pop_back();
    return cell;
  }

  // Hands out no more cells.
  void Close() {
    std::lock_guard<std::mutex> lock(mutex_);
    todo_.clear();
  }

  // Keeps the result as its file holds it (parsed back from `json`), so
  // that a result is the same whether it was run now or resumed.
  void Finish(const std::string& json) {
    CellResult result = ParseCellResultJson(campaign_, json, "a worker's result");
    io::WriteTextFileAtomically((fs::path(cells_dir_) / CellFileName(result.cell)).string(),
                                json + "\n");
    std::lock_guard<std::mutex> lock(mutex_);
    FOA_CHECK(!results_[static_cast<std::size_t>(result.cell)])
        << "cell " << result.cell << " finished twice";
    results_[static_cast<std::size_t>(result.cell)] = std::move(result);
    ++done_;
    if (options_.progress) options_.progress(done_, static_cast<long long>(results_.size()));
  }

  std::vector<CellResult> TakeResults() {
    std::vector<CellResult> cells;
    cells.reserve(results_.size());
    for (std::optional<CellResult>& result : results_) {
      FOA_CHECK(result.has_value()) << "a cell was never run";
      cells.push_back(std::move(*result));
    }
    return cells;
  }

 private:
  const CampaignFile& campaign_;
  const CampaignOptions& options_;
  std::string cells_dir_;
  std::mutex mutex_;
  std::vector<long long> todo_;
  std::vector<std::optional<CellResult>> results_;
  long long done_ = 0;
  long long resumed_ = 0;
};

// The results already in <out>/cells, by cell; refuses another campaign's,
// and, without `resume`, any.
std::vector<std::optional<CellResult>> ReadKnownCells(const CampaignFile& campaign,
                                                      const CampaignOptions& options) {
  std::vector<std::optional<CellResult>> known(static_cast<std::size_t>(campaign.num_cells()));
  OutputFolder::CheckDirectory(options.out_directory);
  const fs::path cells_dir = fs::path(options.out_directory) / "cells";
  std::error_code error;
  if (!fs::is_directory(cells_dir, error)) return known;
  fs::directory_iterator entries(cells_dir, error);
  if (error) {
    throw InputError(cells_dir.string(), "", "cannot list the cells: " + error.message());
  }
  for (const fs::directory_entry& entry : entries) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.' || entry.path().extension() != ".json") continue;
    if (!options.resume) {
      throw InputError("command line", "--out",
                       options.out_directory +
                           " holds a campaign's cells already: add --resume to go on with it, or "
                           "choose another --out");
    }
    CellResult result = ParseCellResultJson(campaign, io::ReadTextFile(entry.path().string()),
                                            entry.path().string());
    if (CellFileName(result.cell) != name) {
      throw InputError(entry.path().string(), "/cell",
                       "holds cell " + std::to_string(result.cell) + ", not its name's");
    }
    known[static_cast<std::size_t>(result.cell)] = std::move(result);
  }
  return known;
}

// The names the cells will look up, before any runs: the campaign's
// strategies (assigners, or an experiment's own `static`), and for a demo
// base its scenario's metric and, without `strategies:`, its strategies.
void CheckNames(const CampaignFile& campaign, const CampaignRegistries& registries) {
  const auto [metrics, assigners] = Resolved(registries);
  const auto check = [assigners](const std::string& source, const std::string& location,
                                 const std::string& name) {
    if (!assigners->Contains(name)) {
      throw InputError(source, location, "unknown strategy '" + name + "' (see `foa assigners`)");
    }
  };
  for (std::size_t i = 0; i < campaign.strategies.size(); ++i) {
    const std::string& name = campaign.strategies[i];
    if (campaign.base != CampaignBase::kDemo && name == "static") continue;
    check(campaign.source, "/strategies/" + std::to_string(i), name);
  }
  if (campaign.base != CampaignBase::kDemo) return;
  const std::string source =
      campaign.scenario_path.empty() ? "built-in scenario" : campaign.scenario_path;
  const DemoScenario base = ParseDemoScenario(campaign.scenario_text, source);
  if (!metrics->Contains(base.metric)) {
    throw InputError(source, "/metric", "unknown metric '" + base.metric + "' (see `foa metrics`)");
  }
  if (!campaign.strategies.empty()) return;
  for (std::size_t i = 0; i < base.strategies.size(); ++i) {
    check(source, "/strategies/" + std::to_string(i), base.strategies[i]);
  }
}

// Workers of this process: each runs a cell, hands its JSON on, and asks
// for the next, until `next` has no more. After the first exception of a
// worker (a cell file that cannot be written) the others finish the cell
// they run and stop; it is rethrown once they have.
void RunWorkers(int threads, const CampaignFile& campaign, const CampaignRegistries& registries,
                const std::function<std::optional<long long>(const std::string*)>& next) {
  std::mutex mutex;
  std::exception_ptr failure;
  const auto work = [&] {
    try {
      std::string finished;
      const auto failed = [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return failure != nullptr;
      };
      for (std::optional<long long> cell = next(nullptr); cell && !failed();
           cell = failed() ? std::nullopt : next(&finished)) {
        finished = CellResultJson(campaign, RunCampaignCell(campaign, *cell, registries));
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

const std::vector<std::string>& CampaignFigures(CampaignBase base) {
  static const std::vector<std::string> kDemo = {
      "mean_valid_tracks",      "mean_greedy_tracks", "mean_candidates", "rmse",
      "untracked_target_steps", "weight_collapses",   "reassignments"};
  static const std::vector<std::string> kExperiment = {"mse", "variance", "reassignments",
                                                       "fallbacks"};
  return base == CampaignBase::kDemo ? kDemo : kExperiment;
}

CellResult RunCampaignCell(const CampaignFile& campaign, long long cell,
                           const CampaignRegistries& registries) {
  FOA_CHECK(cell >= 0 && cell < campaign.num_cells()) << "no cell " << cell;
  CellResult result;
  result.cell = cell;
  result.values = campaign.CellValues(cell);
  const Clock::time_point start = Clock::now();
  try {
    RunCell(campaign, cell, registries, result);
  } catch (const InputError& error) {
    result.error = (error.location().empty() ? "" : error.location() + ": ") + error.message();
  } catch (const std::exception& error) {
    result.error = error.what();
  } catch (...) {
    result.error = "the run threw something that is not a std::exception";
  }
  if (!result.error.empty()) {
    result.strategies.clear();
    result.figures.clear();
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

std::string CellResultJson(const CampaignFile& campaign, const CellResult& result) {
  nlohmann::ordered_json json;
  json["campaign"] = campaign.Fingerprint();
  json["cell"] = result.cell;
  json["values"] = result.values;
  json["error"] =
      result.error.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(result.error);
  json["strategies"] = result.strategies;
  json["figures"] = result.figures;
  json["seconds"] = result.seconds;
  // Messages may hold bytes that are not UTF-8 (a file's, a plugin's).
  return json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

CellResult ParseCellResultJson(const CampaignFile& campaign, const std::string& text,
                               const std::string& source) {
  CellResult result;
  try {
    const nlohmann::json json = nlohmann::json::parse(text);
    if (json.at("campaign").get<std::string>() != campaign.Fingerprint()) {
      throw InputError(source, "/campaign",
                       "is another campaign's result (a different file, base scenario, grid or "
                       "strategies): choose another --out");
    }
    result.cell = json.at("cell").get<long long>();
    if (result.cell < 0 || result.cell >= campaign.num_cells()) {
      throw InputError(source, "/cell", "no such cell: " + std::to_string(result.cell));
    }
    result.values = json.at("values").get<std::vector<std::string>>();
    if (result.values != campaign.CellValues(result.cell)) {
      throw InputError(source, "/values", "are not the values of its cell");
    }
    if (!json.at("error").is_null()) result.error = json.at("error").get<std::string>();
    result.strategies = json.at("strategies").get<std::vector<std::string>>();
    result.figures = json.at("figures").get<std::vector<std::vector<double>>>();
    result.seconds = json.at("seconds").get<double>();
  } catch (const nlohmann::json::exception& error) {
    throw InputError(source, "", std::string("not a campaign cell's result: ") + error.what());
  }
  const std::size_t figures = CampaignFigures(campaign.base).size();
  bool shaped = result.figures.size() == result.strategies.size() &&
                (result.error.empty() || result.strategies.empty());
  for (const std::vector<double>& row : result.figures) shaped = shaped && row.size() == figures;
  if (!shaped) throw InputError(source, "/figures", "do not match its strategies and figures");
  return result;
}

CampaignResult RunCampaign(const CampaignFile& campaign, const CampaignOptions& options) {
  if (options.num_threads < 1 || options.num_threads > kMaxThreads) {
    throw InputError("command line", "--threads",
                     "must be in [1, " + std::to_string(kMaxThreads) + "], got " +
                         std::to_string(options.num_threads));
  }
  const Clock::time_point start = Clock::now();
  CampaignResult result;
  if (RankFromLauncher().rank != 0) {
    result.gathered = false;
    const std::unique_ptr<internal::MpiWorld> world = internal::MpiWorld::JoinIfLaunched();
    if (!world || !world->BroadcastFromRoot(false)) return result;
    result.processes = world->size();
    try {
      RunWorkers(options.num_threads, campaign, options.registries,
                 [&world](const std::string* finished) { return world->NextCell(finished); });
    } catch (const std::exception& error) {
      // Rank 0 waits for this rank's workers: end the job.
      world->Abort(error.what());
    }
    return result;
  }

  // Rank 0: its checks first; when they fail the other ranks are told to
  // stop.
  std::optional<CellQueue> queue;
  try {
    CheckNames(campaign, options.registries);
    std::vector<std::optional<CellResult>> known = ReadKnownCells(campaign, options);
    queue.emplace(campaign, options, std::move(known));
  } catch (...) {
    if (const auto world = internal::MpiWorld::JoinIfLaunched()) world->BroadcastFromRoot(false);
    throw;
  }
  const auto local_next = [&queue](const std::string* finished) {
    if (finished != nullptr) queue->Finish(*finished);
    return queue->Next();
  };
  if (RankFromLauncher().size <= 1) {
    RunWorkers(options.num_threads, campaign, options.registries, local_next);
  } else {
    // Its own workers start at once, while this thread joins the MPI job
    // (MPI_Init takes about 0.1 s) and then serves the other ranks; only
    // this thread calls MPI.
    std::exception_ptr failure;
    std::thread workers([&] {
      try {
        RunWorkers(options.num_threads, campaign, options.registries, local_next);
      } catch (...) {
        failure = std::current_exception();
        queue->Close();  // the other ranks get no more cells either
      }
    });
    std::unique_ptr<internal::MpiWorld> world;
    try {
      world = internal::MpiWorld::JoinIfLaunched();
    } catch (...) {
      queue->Close();  // the workers take no more cells
      workers.join();
      throw;
    }
    if (world) {
      result.processes = world->size();
      world->BroadcastFromRoot(true);
      try {
        world->ServeCells([&queue] { return queue->Next(); },
                          [&queue](const std::string& json) { queue->Finish(json); },
                          options.num_threads);
      } catch (const std::exception& error) {
        // The other ranks wait on this one: end them all.
        world->Abort(error.what());
      } catch (...) {
        world->Abort("rank 0 met an exception that is not a std::exception");
      }
    }
    workers.join();
    if (failure) std::rethrow_exception(failure);
  }
  result.resumed = queue->resumed();
  result.cells = queue->TakeResults();
  for (const CellResult& cell : result.cells) result.failed += !cell.error.empty();
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace foa::simulation
