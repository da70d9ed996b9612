// Campaigns (`foa campaign`, docs/campaigns.md): every cell of a campaign
// file's grid (campaign_file.h) run once, each a seeded run of the demo or
// an experiment with every strategy, in threads, across the ranks of an
// MPI job, or both; the results kept one file a cell, so that a stopped
// campaign resumes where it stopped; and its outputs: cells.csv,
// summary.json (means, 95% intervals, paired differences) and the plots.
//
//   foa::simulation::CampaignFile file =
//       foa::simulation::LoadCampaignFile("campaigns/gain.yaml");
//   foa::simulation::CampaignOptions options;
//   options.out_directory = "gain-out";
//   options.num_threads = 2;
//   foa::simulation::CampaignResult result = foa::simulation::RunCampaign(file, options);
//   if (result.gathered) foa::simulation::CampaignOutputs(file, result.cells).Write("gain-out");
//
// How the cells are shared: one queue, on the process of rank 0, hands the
// next cell to whichever worker asks first — its own threads', or, under
// `mpirun`, those of the other ranks, which ask it by message and send each
// result back. Rank 0 writes each result as it arrives, atomically, to
// <out>/cells/<cell>.json; the outputs are made from those files' contents
// in cell order, so they are byte-identical for any number of threads and
// ranks, and after any number of resumptions (the `seconds` column aside).
//
// Warnings:
//  1. A cell's failure (a bad value, a plugin that throws) is its result:
//     CellResult::error, in cells.csv, left out of the statistics; the
//     other cells run. RunCampaign's own InputErrors (an --out holding
//     another campaign's or, without `resume`, any campaign's cell files;
//     an unknown strategy or metric, the campaign's or a demo base's) come
//     before any cell runs.
//  2. MPI: a process joins its job's world when Open MPI's `mpirun` (or a
//     launcher that sets PMI_RANK and PMI_SIZE; not `srun --mpi=pmix`, which
//     sets neither) started it and foa was built with MPI (kBuiltWithMpi),
//     through the module libfoa_campaign_mpi.so, opened then only (from
//     the build tree, the install's lib folder, or $FOA_MPI_MODULE).
//     RunCampaign initializes MPI and finalizes it, so a process runs one
//     campaign across ranks. Every rank must run the same campaign with the
//     same options. A rank that dies ends the job (mpirun's rule): the cells
//     already written stay, and `resume` runs the rest.
//  3. Built without MPI, processes that mpirun started do not share cells:
//     rank 0 runs every cell, the others none (MpiNote() says so).
#pragma once

#include <string>
#include <vector>

#include "foa/registry.h"
#include "foa/simulation/campaign_file.h"
#include "foa/simulation/output_folder.h"
#include "foa/simulation/progress.h"

namespace foa::simulation {

// Whether this build can share cells across MPI ranks.
extern const bool kBuiltWithMpi;

// The rank and size a launcher (mpirun) gave this process in its
// environment (Open MPI's OMPI_COMM_WORLD_*, or PMI_RANK and PMI_SIZE);
// {0, 1} when none did.
struct LauncherRank {
  int rank = 0;
  int size = 1;
};
LauncherRank RankFromLauncher();

// Empty; or, when a launcher started this process as one of several ranks
// of a build without MPI, a one-line note of what happens and how to
// enable MPI.
std::string MpiNote();

// The figures of a base's runs, per strategy, in the columns' order:
//  demo: mean_valid_tracks, mean_greedy_tracks, mean_candidates, rmse,
//        untracked_target_steps, weight_collapses, reassignments
//        (DemoStrategySummary);
//  line, circle: mse, variance, reassignments, fallbacks (StrategyOutcome).
const std::vector<std::string>& CampaignFigures(CampaignBase base);

struct CellResult {
  long long cell = 0;
  std::vector<std::string> values;  // the cell's value of each axis
  std::string error;                // empty: the run succeeded
  // When it did: the strategies in the run's order, and figures[s][f] of
  // strategy s, figure f of CampaignFigures().
  std::vector<std::string> strategies;
  std::vector<std::vector<double>> figures;
  double seconds = 0.0;  // wall time of the run
};

// Where strategy and metric names are looked up; null: the built-ins. They
// must outlive the calls.
struct CampaignRegistries {
  const MetricRegistry* metrics = nullptr;
  const AssignerRegistry* assigners = nullptr;
};

// Runs one cell on one thread. Never throws for the cell's own failure,
// which is the result's `error`.
CellResult RunCampaignCell(const CampaignFile& campaign, long long cell,
                           const CampaignRegistries& registries = {});

// The cell file's JSON (one line), and back: a file that is not one, or is
// another campaign's (its fingerprint or its values differ), throws
// InputError naming `source`.
std::string CellResultJson(const CampaignFile& campaign, const CellResult& result);
CellResult ParseCellResultJson(const CampaignFile& campaign, const std::string& text,
                               const std::string& source);

struct CampaignOptions {
  std::string out_directory = "foa-campaign-out";
  // Cells run side by side in each process, each on one thread, >= 1.
  int num_threads = 1;
  // Keep the cells already in <out>/cells and run only the others.
  bool resume = false;
  CampaignRegistries registries;
  // (cells done, cells), resumed ones included, after each cell; on rank 0
  // only, one call at a time, from any of its threads.
  ProgressCallback progress;
};

struct CampaignResult {
  // False on the ranks other than 0, which hold no results.
  bool gathered = true;
  int processes = 1;              // the MPI ranks that shared the cells
  std::vector<CellResult> cells;  // every cell, in order
  long long resumed = 0;          // cells read from <out>/cells
  long long failed = 0;           // cells whose run failed
  double wall_seconds = 0.0;
};

// Runs every cell of `campaign` not yet in <out>/cells (warnings 1-3).
CampaignResult RunCampaign(const CampaignFile& campaign, const CampaignOptions& options);

// cells.csv: one row per cell and strategy (one with an empty strategy for a
// failed cell) under the header
//   cell,<axis keys...>,strategy,<figures...>,error,seconds
std::string CampaignCellsCsv(const CampaignFile& campaign, const std::vector<CellResult>& cells);
// summary.json: per grid point (the axes but `seed`) and strategy, each
// figure's n, mean, standard deviation and 95% interval, and per pair of
// strategies the same of their paired difference (docs/campaigns.md). No
// timing, so byte-identical from run to run.
std::string CampaignSummaryJson(const CampaignFile& campaign, const std::vector<CellResult>& cells);
// The terminal table: per grid point and strategy, three figures' means
// with their intervals (the demo's valid tracks, RMSE and reassignments;
// an experiment's mse, variance and reassignments), and the paired
// differences.
std::string CampaignTable(const CampaignFile& campaign, const std::vector<CellResult>& cells);
// cells.csv, summary.json, and per figure and grid axis of two or more
// values (but `seed`) a plot of the means against the axis with interval
// bars, one line per strategy, and one of the paired differences:
// <figure>-vs-<axis>.png/.svg and <figure>-difference-vs-<axis>.png/.svg
// (the other axes at their first value, named in the title).
OutputFolder CampaignOutputs(const CampaignFile& campaign, const std::vector<CellResult>& cells);

}  // namespace foa::simulation
