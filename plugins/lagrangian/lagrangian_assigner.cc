#include "lagrangian/lagrangian_assigner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "greedy/greedy_assigner.h"
#include "lagrangian/ejection_chains.h"
#include "lagrangian/error_descent.h"
#include "two_local/two_local_assigner.h"

namespace foa::plugins {
namespace {

using Clock = std::chrono::steady_clock;

// Steps between two guided packings: each costs a few O(N) passes, a step
// one, so guiding every few steps keeps the two halves in balance.
constexpr int kStepsPerPacking = 5;

// An answer: its packing and value.
struct Answer {
  std::vector<int> packing;
  double total_error = 0.0;

  int count() const { return static_cast<int>(packing.size()); }
  // The objectives' shared order: more tracks, then less total error.
  bool IsBetterThan(const Answer& other) const {
    return count() != other.count() ? count() > other.count() : total_error < other.total_error;
  }
};

class PrimalDualSearch {
 public:
  PrimalDualSearch(const CandidateSet& candidates, Clock::time_point deadline)
      : candidates_(candidates), deadline_(deadline) {}

  bool in_time() const { return Clock::now() < deadline_; }

  // The count searches from `packing` — 2-local's swaps and ejection
  // chains, in turn until neither adds a track — then DescendError.
  Answer Polish(std::vector<int> packing) const {
    // Every search stops at the deadline, so that past it only O(N) steps
    // run: a 2-local pass, the chains a search under way has found, and a
    // DescendError pass.
    std::vector<int> ids = std::move(packing);
    do {
      const AssignmentProblem count{
          .candidates = candidates_, .initial = ids, .time_limit_seconds = SecondsLeft()};
      ids = two_local_.Solve(count).track_ids;
    } while (in_time() && AugmentByChains(candidates_, &ids, deadline_) > 0);
    DescendError(candidates_, &ids, deadline_);
    if (in_time()) DescendByChains(candidates_, &ids, kMaxDescentSearches, deadline_);
    Answer answer{std::move(ids)};
    for (int id : answer.packing) answer.total_error += candidates_[id].error;
    return answer;
  }

  // The packing the prices of `ascent` suggest: targets in ascending order
  // of their least reduced cost, each taking its cheapest free candidate by
  // reduced cost (ties by error, then id). Maximal: a target that finds no
  // free candidate at its turn finds none later.
  std::vector<int> Guided(const PriceAscent& ascent) {
    const std::span<const int> cheapest = ascent.cheapest_of_target();
    order_.clear();
    for (int target = 0; target < candidates_.num_targets(); ++target) {
      if (cheapest[target] >= 0) order_.push_back(target);
    }
    std::sort(order_.begin(), order_.end(), [&](int x, int y) {
      const double cx = ascent.ReducedCost(cheapest[x]);
      const double cy = ascent.ReducedCost(cheapest[y]);
      return cx < cy || (cx == cy && x < y);
    });
    PackingOwners owners(candidates_);
    std::vector<int> packing;
    for (int target : order_) {
      int best = -1;
      double best_cost = 0.0;
      for (int id : candidates_.of_target(target)) {
        if (!owners.IsFree(id)) continue;
        const double cost = ascent.ReducedCost(id);
        if (best < 0 || cost < best_cost ||
            (cost == best_cost && candidates_[id].error < candidates_[best].error)) {
          best = id;
          best_cost = cost;
        }
      }
      if (best >= 0) {
        owners.Take(best);
        packing.push_back(best);
      }
    }
    return packing;
  }

 private:
  // The time to the deadline, s, >= 0; +inf without one.
  double SecondsLeft() const {
    if (deadline_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    return std::max(0.0, std::chrono::duration<double>(deadline_ - Clock::now()).count());
  }

  const CandidateSet& candidates_;
  Clock::time_point deadline_;
  TwoLocalAssigner two_local_;
  std::vector<int> order_;
};

}  // namespace

bool LagrangianAssigner::Options::IsValid(std::string* why) const {
  if (!(gap >= 0 && gap < 1)) {
    *why = "gap must be in [0, 1), got " + std::to_string(gap);
    return false;
  }
  if (max_iterations < 0) {
    *why = "iterations must be >= 0, got " + std::to_string(max_iterations);
    return false;
  }
  return true;
}

AssignerTraits LagrangianAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_max_tracks = true;
  traits.supports_min_error = true;
  traits.max_tracks_ratio = 2.0;  // never below its 2-local start
  traits.decomposable = true;
  traits.summary =
      "sensor-price Lagrangian dual with guided packings, 2-local and error descent: most "
      "tracks then least error, each answer with a proven gap (stats.gap); O(N) per step";
  return traits;
}

std::vector<int> LagrangianAssigner::Assign(const AssignmentProblem& problem,
                                            AssignmentResult* result) const {
  const CandidateSet& candidates = problem.candidates;
  const auto start = Clock::now();
  const auto deadline =
      std::isfinite(problem.time_limit_seconds)
          ? start + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(std::max(0.0, problem.time_limit_seconds)))
          : Clock::time_point::max();
  PrimalDualSearch search(candidates, deadline);

  // 1. The greedy (or warm) start, counted and polished.
  std::vector<int> start_packing = problem.initial;
  {
    PackingOwners owners(candidates);
    for (int id : start_packing) owners.Take(id);
    ExtendGreedilyByError(candidates, owners, &start_packing);
  }
  Answer best = search.Polish(std::move(start_packing));
  auto consider = [&best](Answer answer) {
    if (answer.IsBetterThan(best)) best = std::move(answer);
  };
  long long steps = 0;
  bool stopped_by_time = false;
  // A guided packing after the first step and every kStepsPerPacking after;
  // `last` forces one where the steps stop.
  auto guided_round = [&](PriceAscent& ascent, bool last = false) {
    if (search.in_time() && (last || (ascent.iterations() - 1) % kStepsPerPacking == 0)) {
      consider(search.Polish(search.Guided(ascent)));
    }
  };

  // 2. The count: steps on U(y) until its floor is the answer's count.
  PriceAscent count(candidates, PriceAscent::Bound::kTrackCount, best.count());
  auto count_gap = [&] {
    const double most = std::floor(count.best_value() + 1e-9);
    return most > 0 ? (most - best.count()) / most : 0.0;
  };
  while (count_gap() > options_.gap && count.iterations() < options_.max_iterations) {
    if (!search.in_time()) {
      stopped_by_time = true;
      break;
    }
    if (!count.Step(best.count())) break;
    guided_round(count);
  }
  if (count.iterations() > 0 && !stopped_by_time) guided_round(count, /*last=*/true);
  steps += count.iterations();
  result->certificate.count_prices = count.best_prices();

  // 3. The error at the answer's count, restarted when the count grows.
  if (problem.objective == Objective::kMinError && !stopped_by_time) {
    std::vector<double> prices;
    for (;;) {
      const int n = best.count();
      PriceAscent error(candidates, PriceAscent::Bound::kTotalError, n, prices);
      auto error_gap = [&] {
        return best.total_error > 0 ? (best.total_error - error.best_value()) / best.total_error
                                    : 0.0;
      };
      while (best.count() == n && error_gap() > options_.gap &&
             error.iterations() < options_.max_iterations) {
        if (!search.in_time()) {
          stopped_by_time = true;
          break;
        }
        if (!error.Step(best.total_error)) break;
        guided_round(error);
      }
      if (error.iterations() > 0 && !stopped_by_time) guided_round(error, /*last=*/true);
      steps += error.iterations();
      prices = error.best_prices();
      if (best.count() == n || stopped_by_time) break;
    }
    result->certificate.error_prices = std::move(prices);
  }
  result->stats.iterations = steps;
  if (stopped_by_time) {
    result->status = SolveStatus::kTimeLimitReached;
    result->message = "time limit reached after " + std::to_string(steps) + " price steps";
  }
  return best.packing;
}

}  // namespace foa::plugins
