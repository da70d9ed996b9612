// AssignmentBound: how far an answer can be from the optimum, proven by
// prices on the sensors — a Lagrangian (LP) dual certificate that anyone can
// check in one pass over the candidates.
//
// For any prices y_s >= 0 (one per sensor):
//  * Count. No packing has more than
//        U(y) = sum_s y_s + sum_k max(0, 1 - min_{t in T_k} (y_a + y_b))
//    tracks (T_k: the candidates of target k; t = (a, b, k)). Proof: for a
//    packing P, 1 <= (1 - y_a - y_b) + y_a + y_b for each t in P; the first
//    part is at most target k's term, and each target and sensor is used
//    once. y = 0 gives "every target with a candidate", y = 1/2 "half the
//    sensors"; the best y is the LP relaxation's optimum.
//  * Error. No packing with at least n tracks has total error below
//        L_n(y) = (sum of the n smallest m_k(y)) - sum_s y_s,
//        m_k(y) = min_{t in T_k} (error_t + y_a + y_b).
//    Proof: for a packing P with |P| >= n, sum_{t in P} error_t =
//    sum_{t in P} (error_t + y_a + y_b) - sum_{s used by P} y_s, and
//    sum_{t in P} m_k >= the n smallest m_k (all m_k >= 0). This is the
//    Lagrangian relaxation of the sensor rows of the min-error program with
//    the count row "at least n tracks"; its best y gives the LP bound.
// Both objectives rank packings by count, then error (assigner.h), so an
// answer with n tracks and error E is proven within the gap
//   count: (U - n) / U,   error: (E - L_n) / E
// of the optimum. Prices add across connected components (their sensors are
// disjoint), so certificates of components merge by copying prices.
//
// PriceAscent finds good prices by projected supergradient steps (Polyak's
// step toward the best known answer, halved when progress stalls: Held,
// Wolfe and Crowder 1974). Each step is one O(N) pass over the candidates;
// the bound improves monotonically in best_value(), converging to the LP
// bound, never past it.
//
//   foa::PriceAscent ascent(candidates, foa::PriceAscent::Bound::kTotalError, answer.num_tracks);
//   for (int i = 0; i < 200 && ascent.Gap(answer.total_error) > 1e-3; ++i) {
//     ascent.Step(answer.total_error);
//   }
//   double lower_bound = ascent.best_value();
//
// Warnings:
//  1. Values are computed in floating point; the reported bounds are
//     shifted by a relative 1e-12 of their terms toward safety, and the
//     count bound is floored, so they hold exactly for the candidates given.
//  2. Errors up to kMaxTrackError are allowed; a bound over errors near it
//     carries their magnitude and says little about the small ones.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "foa/candidate_set.h"

namespace foa {

// The prices that prove an answer's bounds; either may be empty (no bound of
// that kind). One price per sensor, >= 0.
struct Certificate {
  std::vector<double> count_prices = {};
  std::vector<double> error_prices = {};
};

struct CertifiedBounds {
  // No packing has more tracks; absent without count prices.
  std::optional<long long> upper_bound;
  // No packing with at least `num_tracks` tracks has less total error;
  // absent without error prices.
  std::optional<double> lower_bound;
};

// U(y) (count prices) and L_n(y) (error prices) of the header, for
// n = num_tracks, each made safe against rounding (warning 1). U(y) splits
// into one sum per connected component of the candidates
// (candidate_components.h), each bounding that component's tracks: each is
// floored on its own, a bound at least as tight as flooring the total.
CertifiedBounds EvaluateCertificate(const CandidateSet& candidates, const Certificate& certificate,
                                    int num_tracks);

// Reduced-cost fixing (Crowder, Johnson and Padberg 1983) by a
// certificate's prices: the candidates that can be part of a packing at
// least as good as a given one. A search for such a packing may leave every
// other candidate out. With m_k the least reduced cost of target k:
//  * Count prices y, at least n tracks. With z_k = max(0, 1 - m_k(y)),
//    m_k the least y_a + y_b over T_k, each candidate's
//    r_t = y_a + y_b + z_k - 1 is >= 0, and a packing P containing t has
//        |P| = sum_{u in P} (y_a + y_b + z_k - r_u) <= U(y) - r_t.
//    Kept: the candidates with U(y) - r_t >= n.
//  * Error prices y, at least n >= 1 tracks, total error at most E. With
//    r_t = error_t + y_a + y_b, a packing P containing t (of target k) with
//    |P| >= n has
//        error(P) >= L_n(y) + r_t - min(m_k, m_(n)),
//    m_(n) the n-th smallest m_j: t's term replaces k's among the n
//    smallest, or the largest of them when k is not one. Kept: the
//    candidates with that bound <= E.
// At the LP relaxation's optimal prices r_t is the LP reduced cost, and on
// near-integral programs few candidates are kept (docs/PERFORMANCE.md:
// 8,000 of 293,535 on the dense instance). Both keep a rounding margin
// (warning 1) and return ascending ids in O(N + S + T).
std::vector<int> CandidatesReachingCount(const CandidateSet& candidates,
                                         std::span<const double> count_prices, int num_tracks);
std::vector<int> CandidatesWithinError(const CandidateSet& candidates,
                                       std::span<const double> error_prices, int num_tracks,
                                       double total_error);

class PriceAscent {
 public:
  enum class Bound {
    kTrackCount,  // minimise U(y): an upper bound on the count
    kTotalError   // maximise L_n(y): a lower bound on the error at n tracks
  };

  // Prices start at 0 (or at `start`, one per sensor, clamped to >= 0).
  PriceAscent(const CandidateSet& candidates, Bound bound, int num_tracks,
              std::span<const double> start = {});

  // One projected supergradient step, Polyak's length toward `target`: the
  // best known answer's value (its count for kTrackCount, its error for
  // kTotalError). Returns false once a step can change nothing (the
  // supergradient vanishes, or the bound meets the target).
  bool Step(double target);

  // The bound at the current prices, unrounded.
  double value() const { return value_; }
  // The best bound seen and its prices.
  double best_value() const { return best_value_; }
  const std::vector<double>& best_prices() const { return best_prices_; }
  const std::vector<double>& prices() const { return prices_; }
  int iterations() const { return iterations_; }

  // At the current prices: per target, the candidate of least reduced cost
  // (error + y_a + y_b for kTotalError, y_a + y_b for kTrackCount), or -1.
  std::span<const int> cheapest_of_target() const { return cheapest_; }
  // The reduced cost of candidate `id` at the current prices.
  double ReducedCost(int id) const;
  // Per target, m_k: the least reduced cost of its candidates, +inf for a
  // target without candidates.
  std::span<const double> least_reduced_costs() const { return least_cost_; }

 private:
  // Halve the step after this many steps without a better bound; stop
  // when the step factor falls below the smallest.
  static constexpr int kStallLimit = 10;
  static constexpr double kSmallestStepFactor = 1e-4;

  void Evaluate();

  struct Entry {  // a candidate, target-major
    std::int32_t sensor_a, sensor_b;
    double cost;  // error (kTotalError) or 0 (kTrackCount)
  };
  const CandidateSet& candidates_;
  Bound bound_;
  int num_tracks_;
  std::vector<Entry> entries_;              // candidates in of_target order
  std::vector<std::int32_t> entry_ids_;     // entries_[i] is candidate entry_ids_[i]
  std::vector<std::int64_t> target_begin_;  // CSR over entries_
  std::vector<double> prices_;
  std::vector<double> best_prices_;
  std::vector<int> cheapest_;
  std::vector<double> least_cost_;  // m_k per target, +inf without candidates
  std::vector<double> gradient_;
  std::vector<int> order_;  // scratch for the n smallest m_k
  double value_ = 0.0;
  double best_value_ = 0.0;
  double step_factor_ = 1.0;
  int stalled_ = 0;
  int iterations_ = 0;
};

}  // namespace foa
