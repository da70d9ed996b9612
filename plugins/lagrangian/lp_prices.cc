#include "lagrangian/lp_prices.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ClpEventHandler.hpp"
#include "ClpSimplex.hpp"
#include "CoinPackedMatrix.hpp"
#include "lagrangian/stop_at_deadline.h"

namespace foa::plugins {
namespace {

using Clock = std::chrono::steady_clock;

// A reduced cost below minus this prices a candidate in: Clp's own dual
// tolerance, so that a column Clp counts as optimal is not priced again.
constexpr double kPricingTolerance = 1e-7;

// The median of the targets' least positive errors, or 1 without any: the
// unit of the master's costs (header, warning 2).
double ErrorScale(const CandidateSet& candidates) {
  std::vector<double> least;
  for (int target = 0; target < candidates.num_targets(); ++target) {
    double best = std::numeric_limits<double>::infinity();
    for (int id : candidates.of_target(target)) best = std::min(best, candidates[id].error);
    if (best > 0 && std::isfinite(best)) least.push_back(best);
  }
  if (least.empty()) return 1.0;
  std::nth_element(least.begin(), least.begin() + least.size() / 2, least.end());
  return least[least.size() / 2];
}

}  // namespace

LpPrices::LpPrices(const CandidateSet& candidates)
    : candidates_(candidates),
      master_(std::make_unique<ClpSimplex>()),
      scale_(ErrorScale(candidates)),
      column_of_(candidates.size(), -1),
      prices_(candidates.num_sensors(), 0.0) {
  // Rows: the sensors, the targets, then sum_t x_t (bounds set by Solve()).
  const int num_rows = candidates.num_sensors() + candidates.num_targets() + 1;
  const std::vector<double> row_lower(num_rows, -COIN_DBL_MAX);
  const std::vector<double> row_upper(num_rows, 1.0);
  CoinPackedMatrix empty(/*colordered=*/true, 0.0, 0.0);
  empty.setDimensions(num_rows, 0);
  master_->loadProblem(empty, nullptr, nullptr, nullptr, row_lower.data(), row_upper.data());
  master_->setLogLevel(0);
  master_->messageHandler()->setLogLevel(0);
  // Column 0: the shortfall of the count row, so that every master is
  // feasible (its cost is set by Solve()).
  const int count_row = num_rows - 1;
  const CoinBigIndex starts[] = {0, 1};
  const double lower = 0.0, upper = COIN_DBL_MAX, cost = 0.0, one = 1.0;
  master_->addColumns(1, &lower, &upper, &cost, starts, &count_row, &one);
  candidate_of_column_.push_back(-1);
  std::vector<int> initial;
  std::vector<int> order;
  for (int target = 0; target < candidates.num_targets(); ++target) {
    const std::span<const std::int32_t> own = candidates.of_target(target);
    order.assign(own.begin(), own.end());
    const auto end = order.begin() + std::min<std::size_t>(kInitialColumns, order.size());
    std::partial_sort(order.begin(), end, order.end(), [&](int x, int y) {
      return candidates[x].error < candidates[y].error ||
             (candidates[x].error == candidates[y].error && x < y);
    });
    initial.insert(initial.end(), order.begin(), end);
  }
  AddColumns(initial);
}

LpPrices::~LpPrices() = default;

double LpPrices::Cost(PriceAscent::Bound bound, int id) const {
  return bound == PriceAscent::Bound::kTrackCount ? -1.0 : candidates_[id].error / scale_;
}

void LpPrices::AddColumns(std::span<const int> ids) {
  const int num_sensors = candidates_.num_sensors();
  const int count_row = num_sensors + candidates_.num_targets();
  std::vector<CoinBigIndex> starts = {0};
  std::vector<int> rows;
  std::vector<double> costs;
  for (int id : ids) {
    const CandidateTrack& track = candidates_[id];
    if (column_of_[id] >= 0 || !(track.error / scale_ <= kMaxScaledError)) continue;
    column_of_[id] = static_cast<int>(candidate_of_column_.size());
    candidate_of_column_.push_back(id);
    rows.insert(rows.end(),
                {track.sensor_a, track.sensor_b, num_sensors + track.target, count_row});
    starts.push_back(static_cast<CoinBigIndex>(rows.size()));
    costs.push_back(Cost(bound_, id));
  }
  const int added = static_cast<int>(costs.size());
  if (added == 0) return;
  // No upper bound on x_t (the target row implies x_t <= 1): with one, a
  // column at its bound would escape the row duals, and the prices would
  // not price it.
  const std::vector<double> lower(added, 0.0), upper(added, COIN_DBL_MAX);
  const std::vector<double> ones(rows.size(), 1.0);
  master_->addColumns(added, lower.data(), upper.data(), costs.data(), starts.data(), rows.data(),
                      ones.data());
}

int LpPrices::Price() {
  const int num_sensors = candidates_.num_sensors();
  const int count_row = num_sensors + candidates_.num_targets();
  // Clp's row duals pi: a "<=" row of a minimisation has pi <= 0, the
  // ">= n" row pi >= 0; the reduced cost is c_t - pi . column_t.
  const double* pi = master_->dualRowSolution();
  std::vector<int> entering;
  std::vector<std::pair<double, int>> best;
  for (int target = 0; target < candidates_.num_targets(); ++target) {
    best.clear();
    const double base = -pi[num_sensors + target] - pi[count_row];
    for (int id : candidates_.of_target(target)) {
      if (column_of_[id] >= 0) continue;
      const CandidateTrack& track = candidates_[id];
      const double reduced = Cost(bound_, id) + base - pi[track.sensor_a] - pi[track.sensor_b];
      if (reduced < -kPricingTolerance) best.emplace_back(reduced, id);
    }
    const auto end = best.begin() + std::min<std::size_t>(kColumnsPerPass, best.size());
    std::partial_sort(best.begin(), end, best.end());
    for (auto it = best.begin(); it != end; ++it) entering.push_back(it->second);
  }
  const int before = num_columns();
  AddColumns(entering);
  return num_columns() - before;
}

LpPrices::Status LpPrices::Solve(PriceAscent::Bound bound, int num_tracks,
                                 Clock::time_point deadline) {
  if (bound != bound_) dual_feasible_ = false;  // new costs
  bound_ = bound;
  const bool count = bound == PriceAscent::Bound::kTrackCount;
  const int count_row = candidates_.num_sensors() + candidates_.num_targets();
  master_->setObjectiveCoefficient(kShortfall, count ? 0.0 : kMissingTrackCost);
  for (int column = kShortfall + 1; column <= num_columns(); ++column) {
    master_->setObjectiveCoefficient(column, Cost(bound, candidate_of_column_[column]));
  }
  // A new bound on the count row keeps the basis dual feasible.
  master_->setRowLower(count_row, count ? -COIN_DBL_MAX : static_cast<double>(num_tracks));
  master_->setRowUpper(count_row, COIN_DBL_MAX);
  Status status = Run(deadline, [this] { return Price() > 0; });
  if (status == Status::kFailed) {
    // The master's state says nothing: no prices from it.
    std::fill(prices_.begin(), prices_.end(), 0.0);
    count_prices_.clear();
    support_.clear();
    return status;
  }
  Extract(bound);
  return status;
}

template <typename Next>
LpPrices::Status LpPrices::Run(Clock::time_point deadline, Next next) {
  const StopAtDeadline stop(deadline);
  if (deadline != Clock::time_point::max()) master_->passInEventHandler(&stop);  // cloned
  Status status = Status::kOptimal;
  for (;;) {
    // Dual simplex where the basis is dual feasible: the slack basis of the
    // error program (every cost >= 0), or an optimal basis after bounds
    // changed. Otherwise it is primal feasible (columns only entered; the
    // shortfall takes up a higher count row): primal simplex.
    if (dual_feasible_ && bound_ == PriceAscent::Bound::kTotalError) {
      master_->dual();
    } else {
      master_->primal();
    }
    iterations_ += master_->numberIterations();
    ++passes_;
    if (master_->status() != 0) {
      status = master_->status() == 5 || Clock::now() >= deadline ? Status::kTimeLimitReached
                                                                  : Status::kFailed;
      break;
    }
    dual_feasible_ = true;  // optimal
    if (Clock::now() >= deadline) {
      status = Status::kTimeLimitReached;
      break;
    }
    if (!next()) break;
  }
  if (status != Status::kOptimal) dual_feasible_ = false;
  const ClpEventHandler carry_on;
  master_->passInEventHandler(&carry_on);
  return status;
}

std::vector<int> LpPrices::Dive(Clock::time_point deadline) {
  std::vector<int> fixed, barred;
  std::vector<int> last;  // the columns fixed in the last round
  std::size_t most = std::numeric_limits<std::size_t>::max();  // fixings a round
  double shortfall = 0.0;
  int rounds = 0;
  auto next_round = [&] {
    const double* x = master_->primalColumnSolution();
    if (!last.empty() && x[kShortfall] > shortfall + kIntegral) {
      // The last round lost tracks: undo it, and bar a single fixing, or
      // retry the better half of several.
      for (int column : last) master_->setColumnLower(column, 0.0);
      fixed.resize(fixed.size() - last.size());
      if (last.size() == 1) {
        master_->setColumnUpper(last[0], 0.0);
        barred.push_back(last[0]);
      }
      most = std::max<std::size_t>(1, last.size() / 2);
      last.clear();
      return true;
    }
    shortfall = x[kShortfall];
    if (++rounds > kMaxDiveRounds) return false;
    std::vector<std::pair<double, int>> high;
    int largest = -1;
    for (int column = kShortfall + 1; column <= num_columns(); ++column) {
      if (x[column] <= kIntegral || x[column] >= 1.0 - kIntegral) continue;
      if (x[column] >= kFixAtOnce) high.emplace_back(-x[column], column);
      if (largest < 0 || x[column] > x[largest]) largest = column;
    }
    std::sort(high.begin(), high.end());
    last.clear();
    for (std::size_t i = 0; i < std::min(most, high.size()); ++i) last.push_back(high[i].second);
    if (last.empty() && largest >= 0) last.push_back(largest);
    for (int column : last) master_->setColumnLower(column, 1.0);
    fixed.insert(fixed.end(), last.begin(), last.end());
    return !last.empty();
  };
  if (next_round()) Run(deadline, next_round);
  const double* x = master_->primalColumnSolution();
  std::vector<int> packing;
  for (int column = kShortfall + 1; column <= num_columns(); ++column) {
    if (x[column] >= 1.0 - kIntegral) packing.push_back(candidate_of_column_[column]);
  }
  for (int column : fixed) master_->setColumnLower(column, 0.0);
  for (int column : barred) master_->setColumnUpper(column, COIN_DBL_MAX);
  return packing;
}

void LpPrices::Extract(PriceAscent::Bound bound) {
  const double unit = bound == PriceAscent::Bound::kTrackCount ? 1.0 : scale_;
  const double* pi = master_->dualRowSolution();
  for (int s = 0; s < candidates_.num_sensors(); ++s) {
    const double price = -pi[s] * unit;
    prices_[s] = std::isfinite(price) ? std::max(0.0, price) : 0.0;
  }
  const double objective = master_->objectiveValue();
  value_ = bound == PriceAscent::Bound::kTrackCount ? -objective : objective * unit;
  const double* x = master_->primalColumnSolution();
  shortfall_ = bound == PriceAscent::Bound::kTotalError ? x[kShortfall] : 0.0;
  count_prices_.clear();
  if (shortfall_ > kIntegral) {
    // The count row's dual is kMissingTrackCost here (header, warning 5).
    for (int s = 0; s < candidates_.num_sensors(); ++s) {
      count_prices_.push_back(prices_[s] / (scale_ * kMissingTrackCost));
    }
  }
  support_.clear();
  for (int column = kShortfall + 1; column <= num_columns(); ++column) {
    if (x[column] > kIntegral) support_.emplace_back(candidate_of_column_[column], x[column]);
  }
  std::sort(support_.begin(), support_.end(), [](const auto& p, const auto& q) {
    return p.second > q.second || (p.second == q.second && p.first < q.first);
  });
}

}  // namespace foa::plugins
