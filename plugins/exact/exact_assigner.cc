#include "exact/exact_assigner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "CbcModel.hpp"
#include "CbcStrategy.hpp"
#include "CoinPackedMatrix.hpp"
#include "CoinPackedVector.hpp"
#include "OsiClpSolverInterface.hpp"
#include "greedy/greedy_assigner.h"

namespace foa::plugins {
namespace {

using Clock = std::chrono::steady_clock;

constexpr char kTotalErrorNotProven[] =
    "time limit reached: the track count is proven optimal, the total error is not";

// A maximal packing that takes the candidates by descending preference, then
// ascending error, skipping any that conflicts with one already taken; a
// packing whatever the preference. Given CBC's solution, whose entries are
// within its integrality tolerance of 0 or 1, it returns exactly that packing
// (plus any candidate still free, which only adds tracks); given the 0/1
// vector of a warm start, it completes the warm start greedily.
std::vector<int> MaximalPackingByPreference(const CandidateSet& candidates,
                                            std::span<const double> preference) {
  std::vector<int> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    if (preference[x] != preference[y]) return preference[x] > preference[y];
    const double error_x = candidates[x].error;
    const double error_y = candidates[y].error;
    return error_x != error_y ? error_x < error_y : x < y;
  });
  PackingOwners owners(candidates);
  std::vector<int> packing;
  ExtendGreedily(order, owners, &packing);
  return packing;
}

// The 0/1 vector of a packing, one entry per candidate.
std::vector<double> Indicator(int num_candidates, std::span<const int> ids) {
  std::vector<double> x(num_candidates, 0.0);
  for (int id : ids) x[id] = 1.0;
  return x;
}

// Loads the packing program into `solver`: one binary column per candidate
// with objective `objective`, one "<= 1" row per sensor and per target. A
// sensor or target with a single candidate needs no row: x_t <= 1 is a bound.
void LoadPackingProgram(const CandidateSet& candidates, std::span<const double> objective,
                        OsiClpSolverInterface* solver) {
  const int num_columns = candidates.size();
  CoinPackedMatrix rows(/*colordered=*/false, 0.0, 0.0);
  rows.setDimensions(0, num_columns);
  auto add_row = [&rows](std::span<const std::int32_t> ids) {
    if (ids.size() < 2) return;
    const std::vector<double> ones(ids.size(), 1.0);
    rows.appendRow(static_cast<int>(ids.size()), ids.data(), ones.data());
  };
  for (int sensor = 0; sensor < candidates.num_sensors(); ++sensor) {
    add_row(candidates.of_sensor(sensor));
  }
  for (int target = 0; target < candidates.num_targets(); ++target) {
    add_row(candidates.of_target(target));
  }
  const std::vector<double> column_lower(num_columns, 0.0);
  const std::vector<double> column_upper(num_columns, 1.0);
  const std::vector<double> row_lower(rows.getNumRows(), -solver->getInfinity());
  const std::vector<double> row_upper(rows.getNumRows(), 1.0);
  solver->loadProblem(rows, column_lower.data(), column_upper.data(), objective.data(),
                      row_lower.data(), row_upper.data());
  for (int column = 0; column < num_columns; ++column) solver->setInteger(column);
}

struct PhaseOutcome {
  std::vector<double> solution;  // CBC's best solution, or the start if none
  bool proven_optimal = false;
  long long nodes = 0;
};

// Minimises the program loaded in `solver` by branch and bound, from the
// feasible 0/1 vector `start`, within `seconds` of wall time (+inf for none),
// printing nothing. A new incumbent must beat the last by `cutoff_increment`.
PhaseOutcome MinimiseByBranchAndBound(const OsiClpSolverInterface& solver,
                                      std::span<const double> start, double seconds,
                                      double cutoff_increment) {
  CbcModel model(solver);  // works on its own copy of the solver
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  model.setUseElapsedTime(true);
  if (std::isfinite(seconds)) model.setMaximumSeconds(seconds);
  model.setAllowableGap(0.0);
  model.setAllowableFractionGap(0.0);
  model.setCutoffIncrement(cutoff_increment);

  // CBC's default strategy: cuts at the root (probing, Gomory, knapsack,
  // clique, flow cover, mixed-integer rounding), a rounding heuristic, strong
  // branching. Clique cuts suit set packing: three candidates that pairwise
  // share a sensor or a target hold at most one track even when no single row
  // contains all three, which the plain LP relaxation misses; bare branch
  // and bound is much slower on nearest-sensor instances.
  CbcStrategyDefault strategy(/*cutsOnlyAtRoot=*/1, /*numberStrong=*/5,
                              /*numberBeforeTrust=*/5);
  model.setStrategy(strategy);  // cloned

  const double* objective = model.solver()->getObjCoefficients();
  const double start_value = std::inner_product(start.begin(), start.end(), objective, 0.0);
  model.setBestSolution(start.data(), static_cast<int>(start.size()), start_value,
                        /*check=*/true);
  model.branchAndBound();

  PhaseOutcome outcome;
  const double* best = model.bestSolution();
  outcome.solution = best != nullptr ? std::vector<double>(best, best + start.size())
                                     : std::vector<double>(start.begin(), start.end());
  outcome.proven_optimal = model.isProvenOptimal();
  outcome.nodes = model.getNodeCount();
  return outcome;
}

}  // namespace

AssignerTraits ExactAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_max_tracks = true;
  traits.supports_min_error = true;
  traits.exact = true;
  traits.max_tracks_ratio = 1.0;
  traits.min_error_ratio = 1.0;
  traits.summary =
      "integer program (CBC): most tracks, then least total error, proven optimal; exponential "
      "worst case (3-set packing is NP-hard, paper 3.5)";
  return traits;
}

std::vector<int> ExactAssigner::Assign(const AssignmentProblem& problem,
                                       AssignmentResult* result) const {
  const CandidateSet& candidates = problem.candidates;
  if (candidates.empty()) {
    result->stats.proven_optimal = true;
    result->stats.nodes = 0;
    return {};
  }
  const auto start_time = Clock::now();
  const double limit = problem.time_limit_seconds;
  auto remaining_seconds = [&] {
    return limit - std::chrono::duration<double>(Clock::now() - start_time).count();
  };
  const int num_candidates = candidates.size();

  // Both objectives share the optimum (most tracks, then least total error),
  // so problem.objective does not change the program.
  //
  // Phase 1: minimise -sum x_t, seeded with the warm start completed greedily
  // (so even an early stop keeps at least the greedy count). A better
  // packing has at least one more track, hence the cutoff increment near 1.
  const std::vector<int> warm_start =
      MaximalPackingByPreference(candidates, Indicator(num_candidates, problem.initial));
  OsiClpSolverInterface solver;
  LoadPackingProgram(candidates, std::vector<double>(num_candidates, -1.0), &solver);
  const PhaseOutcome most_tracks = MinimiseByBranchAndBound(
      solver, Indicator(num_candidates, warm_start), remaining_seconds(), 1.0 - 1e-6);
  std::vector<int> packing = MaximalPackingByPreference(candidates, most_tracks.solution);
  result->stats.nodes = most_tracks.nodes;
  if (!most_tracks.proven_optimal) {
    result->status = SolveStatus::kTimeLimitReached;
    result->message = "time limit reached before the track count was proven optimal";
    result->stats.proven_optimal = false;
    return packing;
  }

  // Phase 2: fix the count, minimise the total error. Errors are divided by
  // the largest so the LP sees coefficients in [0, 1]; with every error zero
  // all maximum packings tie and phase 1's answer is already optimal.
  double max_error = 0.0;
  for (const CandidateTrack& track : candidates.tracks()) {
    max_error = std::max(max_error, track.error);
  }
  if (max_error == 0.0) {
    result->stats.proven_optimal = true;
    return packing;
  }
  if (remaining_seconds() <= 0.0) {
    result->status = SolveStatus::kTimeLimitReached;
    result->message = kTotalErrorNotProven;
    result->stats.proven_optimal = false;
    return packing;
  }
  for (int id = 0; id < num_candidates; ++id) {
    solver.setObjCoeff(id, candidates[id].error / max_error);
  }
  std::vector<int> all(num_candidates);
  std::iota(all.begin(), all.end(), 0);
  const double count = static_cast<double>(packing.size());
  solver.addRow(CoinPackedVector(num_candidates, all.data(), 1.0), count, count);
  // A better packing must lower the total error by at least 1e-9 of the
  // largest error: far below any difference that matters.
  const PhaseOutcome least_error = MinimiseByBranchAndBound(
      solver, Indicator(num_candidates, packing), remaining_seconds(), 1e-9);
  packing = MaximalPackingByPreference(candidates, least_error.solution);
  result->stats.nodes = most_tracks.nodes + least_error.nodes;
  result->stats.proven_optimal = least_error.proven_optimal;
  if (!least_error.proven_optimal) {
    result->status = SolveStatus::kTimeLimitReached;
    result->message = kTotalErrorNotProven;
  }
  return packing;
}

}  // namespace foa::plugins
