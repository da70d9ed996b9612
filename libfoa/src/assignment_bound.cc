#include "foa/assignment_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "foa/candidate_components.h"
#include "foa/check.h"

namespace foa {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The targets with candidates whose m_k are the n smallest (all of them when
// n is at least their number), into *chosen; the sum of those m_k.
double SumOfSmallest(std::span<const double> least, int n, std::vector<int>* chosen) {
  chosen->clear();
  for (int target = 0; target < static_cast<int>(least.size()); ++target) {
    if (std::isfinite(least[target])) chosen->push_back(target);
  }
  if (n < static_cast<int>(chosen->size())) {
    std::nth_element(chosen->begin(), chosen->begin() + n, chosen->end(), [&](int x, int y) {
      return least[x] < least[y] || (least[x] == least[y] && x < y);
    });
    chosen->resize(n);
  }
  double sum = 0.0;
  for (int target : *chosen) sum += least[target];
  return sum;
}

// How far a computed bound can be off by rounding: each of the at most
// S + T + 2 additions of a sum of nonnegative terms errs by at most one unit
// roundoff (2^-53) of the running total, which is at most `magnitude`
// (Higham, Accuracy and Stability, 4.2); doubled for the reduced costs'
// own two additions.
double RoundingMargin(const CandidateSet& candidates, double magnitude) {
  const double additions = candidates.num_sensors() + candidates.num_targets() + 4.0;
  return 2.0 * additions * 0x1p-53 * magnitude;
}

}  // namespace

CertifiedBounds EvaluateCertificate(const CandidateSet& candidates, const Certificate& certificate,
                                    int num_tracks) {
  CertifiedBounds bounds;
  auto price_sum = [&candidates](const std::vector<double>& prices) {
    FOA_CHECK(static_cast<int>(prices.size()) == candidates.num_sensors())
        << "a certificate needs one price per sensor, got " << prices.size();
    double sum = 0.0;
    for (double price : prices) {
      FOA_CHECK(price >= 0 && std::isfinite(price)) << "price " << price;
      sum += price;
    }
    return sum;
  };
  if (!certificate.count_prices.empty()) {
    const std::vector<double>& y = certificate.count_prices;
    price_sum(y);  // checks them
    const PriceAscent at(candidates, PriceAscent::Bound::kTrackCount, num_tracks, y);
    std::vector<int> sensor_part, target_part;
    const int num_parts = LabelComponents(candidates, &sensor_part, &target_part);
    std::vector<double> part_value(num_parts, 0.0), part_magnitude(num_parts, 0.0);
    for (int s = 0; s < candidates.num_sensors(); ++s) {
      if (sensor_part[s] < 0) continue;
      part_value[sensor_part[s]] += y[s];
      part_magnitude[sensor_part[s]] += y[s];
    }
    const std::span<const double> least = at.least_reduced_costs();
    for (int k = 0; k < candidates.num_targets(); ++k) {
      if (target_part[k] < 0) continue;
      part_value[target_part[k]] += std::max(0.0, 1.0 - least[k]);
      part_magnitude[target_part[k]] += 1.0 + least[k];
    }
    long long most = 0;
    for (int part = 0; part < num_parts; ++part) {
      most += static_cast<long long>(
          std::floor(part_value[part] + RoundingMargin(candidates, part_magnitude[part])));
    }
    bounds.upper_bound = most;
  }
  if (!certificate.error_prices.empty()) {
    const double prices = price_sum(certificate.error_prices);
    const double value = PriceAscent(candidates, PriceAscent::Bound::kTotalError, num_tracks,
                                     certificate.error_prices)
                             .value();
    // value = (sum of the chosen m_k) - prices, so the sums are value + 2 prices.
    const double magnitude = std::abs(value) + 2.0 * prices;
    bounds.lower_bound = std::max(0.0, value - RoundingMargin(candidates, magnitude));
  }
  return bounds;
}

std::vector<int> CandidatesReachingCount(const CandidateSet& candidates,
                                         std::span<const double> count_prices, int num_tracks) {
  const PriceAscent at(candidates, PriceAscent::Bound::kTrackCount, num_tracks, count_prices);
  const std::span<const double> least = at.least_reduced_costs();
  double magnitude = at.value();  // U(y), a sum of nonnegative terms
  for (int k = 0; k < candidates.num_targets(); ++k) {
    if (std::isfinite(least[k])) magnitude += 1.0 + least[k];
  }
  const double floor = num_tracks - RoundingMargin(candidates, magnitude);
  std::vector<int> kept;
  for (int id = 0; id < candidates.size(); ++id) {
    const double z = std::max(0.0, 1.0 - least[candidates[id].target]);
    const double reduced = at.ReducedCost(id) + z - 1.0;
    if (at.value() - reduced >= floor) kept.push_back(id);
  }
  return kept;
}

std::vector<int> CandidatesWithinError(const CandidateSet& candidates,
                                       std::span<const double> error_prices, int num_tracks,
                                       double total_error) {
  FOA_CHECK(num_tracks >= 1) << num_tracks;
  const PriceAscent at(candidates, PriceAscent::Bound::kTotalError, num_tracks, error_prices);
  const std::span<const double> least = at.least_reduced_costs();
  std::vector<int> chosen;
  const double sum = SumOfSmallest(least, num_tracks, &chosen);
  double nth = kInfinity;  // m_(n): +inf when fewer than n targets have candidates
  if (static_cast<int>(chosen.size()) == num_tracks) {
    nth = 0.0;
    for (int target : chosen) nth = std::max(nth, least[target]);
  }
  // L_n = sum - prices, so the prices are sum - L_n; each bound adds r_t.
  const double prices = sum - at.value();
  std::vector<int> kept;
  for (int id = 0; id < candidates.size(); ++id) {
    const double reduced = at.ReducedCost(id);
    const double bound = at.value() + reduced - std::min(least[candidates[id].target], nth);
    const double margin = RoundingMargin(candidates, sum + prices + 2.0 * reduced + total_error);
    if (bound - margin <= total_error) kept.push_back(id);
  }
  return kept;
}

PriceAscent::PriceAscent(const CandidateSet& candidates, Bound bound, int num_tracks,
                         std::span<const double> start)
    : candidates_(candidates), bound_(bound), num_tracks_(num_tracks) {
  FOA_CHECK(num_tracks >= 0) << num_tracks;
  entries_.reserve(candidates.size());
  entry_ids_.reserve(candidates.size());
  target_begin_.reserve(candidates.num_targets() + 1);
  target_begin_.push_back(0);
  for (int target = 0; target < candidates.num_targets(); ++target) {
    for (int id : candidates.of_target(target)) {
      const CandidateTrack& track = candidates[id];
      entries_.push_back(
          {track.sensor_a, track.sensor_b, bound == Bound::kTotalError ? track.error : 0.0});
      entry_ids_.push_back(id);
    }
    target_begin_.push_back(static_cast<std::int64_t>(entries_.size()));
  }
  prices_.assign(candidates.num_sensors(), 0.0);
  if (!start.empty()) {
    FOA_CHECK(static_cast<int>(start.size()) == candidates.num_sensors()) << start.size();
    for (int s = 0; s < candidates.num_sensors(); ++s) {
      prices_[s] = std::isfinite(start[s]) ? std::max(0.0, start[s]) : 0.0;
    }
  }
  Evaluate();
  best_value_ = value_;
  best_prices_ = prices_;
}

double PriceAscent::ReducedCost(int id) const {
  const CandidateTrack& track = candidates_[id];
  const double cost = bound_ == Bound::kTotalError ? track.error : 0.0;
  return cost + prices_[track.sensor_a] + prices_[track.sensor_b];
}

void PriceAscent::Evaluate() {
  const int num_targets = candidates_.num_targets();
  least_cost_.assign(num_targets, kInfinity);
  cheapest_.assign(num_targets, -1);
  for (int target = 0; target < num_targets; ++target) {
    double least = kInfinity;
    std::int64_t where = -1;
    for (std::int64_t i = target_begin_[target]; i < target_begin_[target + 1]; ++i) {
      const Entry& entry = entries_[i];
      const double reduced = entry.cost + prices_[entry.sensor_a] + prices_[entry.sensor_b];
      if (reduced < least) {
        least = reduced;
        where = i;
      }
    }
    least_cost_[target] = least;
    cheapest_[target] = where < 0 ? -1 : entry_ids_[where];
  }
  const double price_sum = std::accumulate(prices_.begin(), prices_.end(), 0.0);
  // The supergradient of L_n (kTotalError) or the subgradient of U
  // (kTrackCount) in y_s: +-1 per sensor, against the sensors that the
  // cheapest candidates of the counted targets use.
  gradient_.assign(prices_.size(), bound_ == Bound::kTotalError ? -1.0 : 1.0);
  auto count_use = [this](int target, double sign) {
    const CandidateTrack& track = candidates_[cheapest_[target]];
    gradient_[track.sensor_a] += sign;
    gradient_[track.sensor_b] += sign;
  };
  if (bound_ == Bound::kTotalError) {
    value_ = SumOfSmallest(least_cost_, num_tracks_, &order_) - price_sum;
    for (int target : order_) count_use(target, +1.0);
  } else {
    value_ = price_sum;
    for (int target = 0; target < num_targets; ++target) {
      if (least_cost_[target] < 1.0) {
        value_ += 1.0 - least_cost_[target];
        count_use(target, -1.0);
      }
    }
  }
}

bool PriceAscent::Step(double target) {
  // Ascent direction: +gradient for the lower bound, -gradient for the upper
  // one; components that would push a zero price negative are dropped.
  const double sign = bound_ == Bound::kTotalError ? 1.0 : -1.0;
  const double distance = sign * (target - value_);
  if (!(distance > 0)) return false;
  double norm2 = 0.0;
  for (std::size_t s = 0; s < prices_.size(); ++s) {
    const double d = sign * gradient_[s];
    if (prices_[s] > 0 || d > 0) norm2 += d * d;
  }
  if (norm2 == 0.0) return false;
  const double length = step_factor_ * distance / norm2;
  for (std::size_t s = 0; s < prices_.size(); ++s) {
    prices_[s] = std::max(0.0, prices_[s] + length * sign * gradient_[s]);
  }
  ++iterations_;
  Evaluate();
  const bool improved = bound_ == Bound::kTotalError ? value_ > best_value_ : value_ < best_value_;
  if (improved) {
    best_value_ = value_;
    best_prices_ = prices_;
    stalled_ = 0;
  } else if (++stalled_ >= kStallLimit) {
    step_factor_ /= 2;
    stalled_ = 0;
  }
  return step_factor_ > kSmallestStepFactor;
}

}  // namespace foa
