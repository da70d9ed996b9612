#include "foa/plugins/lagrangian/lagrangian_assigner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "foa/plugins/greedy/greedy_assigner.h"
#include "foa/plugins/two_local/two_local_assigner.h"
#include "lagrangian/ejection_chains.h"
#include "lagrangian/error_descent.h"
#include "lagrangian/lp_prices.h"

namespace foa::plugins {
namespace {

using Clock = std::chrono::steady_clock;

// Steps between two guided packings: each costs a few O(N) passes, a step
// one, so guiding every few steps keeps the two halves in balance.
constexpr int kStepsPerPacking = 5;

// LP dives (SolveRelaxation): at the LP's most tracks, then at the count
// reached if that is fewer.
constexpr int kMaxDives = 2;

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

  // The packing the prices of `ascent` suggest: the candidates `first`, in
  // their order, each where still free; then the targets in ascending order
  // of their least reduced cost, each taking its cheapest free candidate by
  // reduced cost (ties by error, then id). Maximal: a target that finds no
  // free candidate at its turn finds none later.
  std::vector<int> Guided(const PriceAscent& ascent, std::span<const int> first = {}) {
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
    ExtendGreedily(first, owners, &packing);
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

// The LP relaxation's sensor duals (lp_prices.h), where it gave them: the
// best prices any certificate has, so no price step can improve on them.
struct LpStart {
  std::vector<double> count_prices;  // empty: none
  bool count_optimal = false;        // count_prices (or 0) minimise U(y)
  std::vector<double> error_prices;  // empty: none
  int error_tracks = -1;             // error_prices maximise L_n(y) for this n
};

// The LP relaxation solved exactly, and its optimum rounded into a packing:
//  1. the error program at `goal` tracks, the trivial bound (the targets
//     with candidates, U(0), and half the sensors); a track short of it
//     costs far more than any error (lp_prices.h), so the optimum holds the
//     most tracks the LP allows, n, and is then solved again at n: the
//     relaxation of the lexicographic objective;
//  2. that optimum rounded twice, each packing polished into *best if
//     better: its support, by descending x_t, taken where still free; then,
//     unless that packing holds n tracks within `gap` of the bound, LP
//     diving (the dive and the support land on different packings of about
//     the same quality, and either can be the better by a percent). The
//     targets either leaves out are guided by the reduced costs;
//  3. when the answer has fewer tracks than U(0), prices that prove the
//     LP's most tracks, n: y = 0 (the targets), y = 1/2 (half the sensors)
//     or, when the first optimum falls short, its duals over a missing
//     track's cost (lp_prices.h, warning 5); the count program only where
//     those do not prove n;
//  4. for kMinError, the error program at the answer's count, for which the
//     certificate speaks, unless that is n.
// The LP gets half the time left, so that the price steps (the fallback)
// have the rest if it does not finish.
LpStart SolveRelaxation(const CandidateSet& candidates, Objective objective, double gap,
                        PrimalDualSearch& search, Clock::time_point time_limit, Answer* best) {
  LpStart start;
  if (candidates.empty() || !search.in_time()) return start;
  const auto now = Clock::now();
  const Clock::time_point deadline =
      time_limit == Clock::time_point::max() ? time_limit : now + (time_limit - now) / 2;
  const std::vector<double> zero(candidates.num_sensors(), 0.0);
  const long long targets = *EvaluateCertificate(candidates, {.count_prices = zero}, 0).upper_bound;
  start.count_optimal = best->count() == targets;  // y = 0 proves it
  int sensors = 0;
  for (int s = 0; s < candidates.num_sensors(); ++s) sensors += !candidates.of_sensor(s).empty();
  const int goal = static_cast<int>(std::min<long long>(targets, sensors / 2));
  using Status = LpPrices::Status;
  using Bound = PriceAscent::Bound;
  LpPrices lp(candidates);
  lp.AddColumns(best->packing);
  const Status root = lp.Solve(Bound::kTotalError, goal, deadline);
  if (root != Status::kOptimal) {
    // Cut short, the master's prices still prove a bound (any prices do),
    // often a better one than y = 0: then they start the steps.
    const int count = best->count();
    if (root == Status::kTimeLimitReached && objective == Objective::kMinError &&
        PriceAscent(candidates, Bound::kTotalError, count, lp.prices()).value() >
            PriceAscent(candidates, Bound::kTotalError, count).value()) {
      start.error_prices = lp.prices();
    }
    return start;
  }
  int n = goal;
  std::vector<double> count_prices(candidates.num_sensors(), 0.0);
  if (lp.shortfall() > LpPrices::kIntegral) {
    n = static_cast<int>(std::floor(goal - lp.shortfall() + LpPrices::kIntegral));
    count_prices = lp.count_prices();
    if (lp.Solve(Bound::kTotalError, n, deadline) != Status::kOptimal) return start;
  } else if (goal < targets) {
    for (int s = 0; s < candidates.num_sensors(); ++s) {
      if (!candidates.of_sensor(s).empty()) count_prices[s] = 0.5;
    }
  }
  const int most = n;  // the LP's most tracks
  // Dive at n; if the answer falls short, dive again at its count (whose
  // prices the certificate needs anyway).
  std::vector<double> prices_at_n;
  std::vector<int> support;
  auto consider = [best](Answer rounded) {
    if (rounded.IsBetterThan(*best)) *best = std::move(rounded);
  };
  for (int dives = 0; dives < kMaxDives; ++dives) {
    prices_at_n = lp.prices();
    const PriceAscent at(candidates, Bound::kTotalError, n, prices_at_n);
    if (!search.in_time()) break;
    support.clear();
    for (const auto& [id, x] : lp.support()) support.push_back(id);
    consider(search.Polish(search.Guided(at, support)));
    const bool met =
        best->count() == n && best->total_error - at.value() <= gap * best->total_error;
    if (!met && search.in_time()) {
      const std::vector<int> dive = lp.Dive(deadline);
      if (!search.in_time()) break;
      consider(search.Polish(search.Guided(at, dive)));
    }
    if (best->count() == n || !search.in_time()) break;
    n = best->count();
    lp.AddColumns(best->packing);
    if (lp.Solve(Bound::kTotalError, n, deadline) != Status::kOptimal) return start;
  }
  start.count_optimal = best->count() == targets;
  if (!start.count_optimal &&
      *EvaluateCertificate(candidates, {.count_prices = count_prices}, 0).upper_bound == most) {
    start.count_prices = std::move(count_prices);
    start.count_optimal = true;
  }
  if (!start.count_optimal && search.in_time() &&
      lp.Solve(Bound::kTrackCount, 0, deadline) == Status::kOptimal) {
    start.count_prices = lp.prices();
    start.count_optimal = true;
  }
  if (objective != Objective::kMinError) return start;
  if (best->count() != n) {
    lp.AddColumns(best->packing);
    if (!search.in_time() ||
        lp.Solve(Bound::kTotalError, best->count(), deadline) != Status::kOptimal) {
      return start;
    }
    prices_at_n = lp.prices();
  }
  start.error_prices = std::move(prices_at_n);
  start.error_tracks = best->count();
  return start;
}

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
      "sensor prices from the LP relaxation's exact duals (Clp, column generation), LP diving, "
      "guided packings, 2-local and error descent: most tracks then least error, each answer "
      "with a proven gap (stats.gap)";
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

  // 2. The LP relaxation's exact duals (lp_prices.h): the best prices any
  //    certificate has, and a near-integral optimum to round.
  const LpStart lp =
      SolveRelaxation(candidates, problem.objective, options_.gap, search, deadline, &best);

  // 3. The count: steps on U(y) until its floor is the answer's count.
  PriceAscent count(candidates, PriceAscent::Bound::kTrackCount, best.count(), lp.count_prices);
  auto count_gap = [&] {
    const double most = std::floor(count.best_value() + 1e-9);
    return most > 0 ? (most - best.count()) / most : 0.0;
  };
  while (!lp.count_optimal && count_gap() > options_.gap &&
         count.iterations() < options_.max_iterations) {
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

  // 4. The error at the answer's count, restarted when the count grows.
  if (problem.objective == Objective::kMinError && !stopped_by_time) {
    std::vector<double> prices = lp.error_prices;
    for (;;) {
      const int n = best.count();
      PriceAscent error(candidates, PriceAscent::Bound::kTotalError, n, prices);
      auto error_gap = [&] {
        return best.total_error > 0 ? (best.total_error - error.best_value()) / best.total_error
                                    : 0.0;
      };
      while (best.count() == n && n != lp.error_tracks && error_gap() > options_.gap &&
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
  if (problem.objective == Objective::kMinError && result->certificate.error_prices.empty()) {
    result->certificate.error_prices = lp.error_prices;
  }
  result->stats.figures.Set("iterations", steps);
  // Past the deadline some search (the LP, a chain search) may have been cut
  // short even where no price loop noticed.
  if (stopped_by_time || !search.in_time()) {
    result->status = SolveStatus::kTimeLimitReached;
    result->message = "time limit reached after " + std::to_string(steps) + " price steps";
  }
  return best.packing;
}

}  // namespace foa::plugins
