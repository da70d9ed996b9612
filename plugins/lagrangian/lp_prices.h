// LpPrices: the best sensor prices of assignment_bound.h, as the exact dual
// of the packing program's LP relaxation, solved by column generation with
// Clp's simplex; its fractional optimum guides the Lagrangian assigner's
// packings.
//
// The two programs over x_t >= 0, one per candidate t = (a, b, k), with a
// row x(s) <= 1 per sensor and x(k) <= 1 per target (paper 3.5), and their
// duals (y_s >= 0 on the sensor rows, z_k >= 0 on the target rows):
//  * count:  max sum_t x_t;  dual  min sum y_s + sum z_k  subject to
//    y_a + y_b + z_k >= 1. At fixed y the best z_k is
//    max(0, 1 - min_{t in T_k} (y_a + y_b)), so the dual's value is U(y):
//    the optimal sensor duals minimise the count bound.
//  * error:  min sum_t e_t x_t subject to sum_t x_t >= n (dual mu >= 0);
//    dual  max n mu - sum y_s - sum z_k  subject to
//    e_t + y_a + y_b + z_k >= mu. At fixed y the best z_k is
//    max(0, mu - m_k(y)), and the best mu the n-th smallest m_k, so the
//    dual's value is L_n(y): the optimal sensor duals maximise the error
//    bound at n tracks.
// By LP duality the bounds at these prices equal the LP optima: the best any
// certificate can prove, which PriceAscent's steps only approach.
//
// Column generation (Gilmore and Gomory 1961; Desrosiers and Luebbecke, "A
// primer in column generation", 2005): the restricted master holds each
// target's kInitialColumns least-error candidates and any added
// (AddColumns); after each master solve every other candidate is priced by
// its reduced cost c_t + y_a + y_b + z_k - mu (c_t = -1 for the count, e_t
// for the error), each target's kColumnsPerPass most negative ones enter,
// and the master is re-solved by primal simplex from its last basis (still
// feasible). When no reduced cost is negative the master's duals are dual
// feasible for the whole program, hence optimal. Each pricing pass is O(N).
// The error program's count row has a shortfall column costing
// kMissingTrackCost a track, so every master is feasible and the optimum
// holds as many tracks, up to n, as the LP allows: n - shortfall().
//
//   foa::plugins::LpPrices lp(candidates);
//   if (lp.Solve(foa::PriceAscent::Bound::kTotalError, n, deadline) ==
//           foa::plugins::LpPrices::Status::kOptimal &&
//       lp.shortfall() == 0) {
//     certificate.error_prices = lp.prices();  // L_n(y) = the LP optimum
//   }
//
// Warnings:
//  1. The prices are valid whatever Clp's tolerances and however the solve
//     ended: any y >= 0 is a certificate (assignment_bound.h), and
//     EvaluateCertificate recomputes the bound from the prices alone. The
//     tolerances only cost tightness: about 1e-7 of the typical error per
//     target. With a shortfall the error prices carry the shortfall's cost
//     and prove little at n: solve again at n - shortfall().
//  2. The master's costs are the errors divided by the median of the
//     targets' least errors, so Clp's absolute tolerances fit any metric's
//     units; candidates whose error exceeds kMaxScaledError times that are
//     left out of the program (the prices stay valid; the bound can only
//     be the weaker for it where such a candidate would be a target's best).
//  3. The deadline is checked after every simplex iteration and between
//     pricing passes; a solve cut short returns kTimeLimitReached with the
//     last master's prices (valid, weaker).
//  4. Clp's simplex is deterministic: so are the prices and the dive.
//  5. At a shortfall the count row's dual is the missing track's cost M, so
//     the error program's duals over M are feasible for the count program
//     but for each candidate's error over M: U(y / M) is the LP's most
//     tracks plus at most the sum of one scaled error per target over M,
//     which kMissingTrackCost keeps far below one track.
#pragma once

#include <chrono>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "foa/assignment_bound.h"
#include "foa/candidate_set.h"

class ClpSimplex;

namespace foa::plugins {

class LpPrices {
 public:
  enum class Status {
    kOptimal,           // no candidate prices out: the LP optimum
    kTimeLimitReached,  // stopped at the deadline
    kFailed             // Clp gave up (numerical trouble): no prices
  };
  // Least-error candidates of each target in the first master.
  static constexpr int kInitialColumns = 4;
  // Candidates of one target entering per pricing pass, most negative first.
  static constexpr int kColumnsPerPass = 5;
  // Scaled errors above this stay out of the program (warning 2).
  static constexpr double kMaxScaledError = 1e4;
  // The error program's cost of each track short of n, scaled: far above
  // any error the program holds, so the count comes first.
  static constexpr double kMissingTrackCost = 1e6;
  // LP diving: fractional columns at least this high are fixed together;
  // at most this many rounds.
  static constexpr double kFixAtOnce = 0.5 + 1e-6;
  static constexpr int kMaxDiveRounds = 40;
  // x_t within this of 0 or 1 counts as integral.
  static constexpr double kIntegral = 1e-6;

  explicit LpPrices(const CandidateSet& candidates);
  ~LpPrices();
  LpPrices(const LpPrices&) = delete;
  LpPrices& operator=(const LpPrices&) = delete;

  // Adds the candidates `ids` to the master (those not in it yet).
  void AddColumns(std::span<const int> ids);

  // Solves the program whose dual prices are best for `bound`: the count, or
  // the error with at least `num_tracks` tracks.
  Status Solve(PriceAscent::Bound bound, int num_tracks,
               std::chrono::steady_clock::time_point deadline);

  // After Solve(): the sensor duals y >= 0 (in the errors' units), one per
  // sensor; the LP optimum (most tracks, or least error) when kOptimal.
  const std::vector<double>& prices() const { return prices_; }
  double value() const { return value_; }
  // After an error Solve(): how many tracks short of `num_tracks` the
  // optimum is, each at kMissingTrackCost (0 when the LP holds them all).
  double shortfall() const { return shortfall_; }
  // After an error Solve() whose optimum falls short: the sensor duals over
  // a missing track's cost, count prices whose U(y) is the LP's most tracks,
  // num_tracks - shortfall(), to within the errors' share (warning 5); so
  // the count program need not be solved. Empty after any other Solve().
  const std::vector<double>& count_prices() const { return count_prices_; }
  // After Solve(): the candidates with x_t > 0, by descending x_t (ties by
  // id), with their x_t.
  const std::vector<std::pair<int, double>>& support() const { return support_; }

  // LP diving, a rounding of the last solve's optimum (of the error
  // program): fixes its fractional columns above 1/2 to 1 (they are
  // disjoint: no row sums past 1), or the largest one if none is, re-solves
  // the master from its dual feasible basis, and repeats until the optimum
  // is integral, kMaxDiveRounds rounds, or the deadline. A round that costs
  // tracks (the shortfall grows) is undone: a single fixing is barred
  // (x_t = 0) instead, and of several only the better half is tried next,
  // and so on. Returns the columns at 1 then (a packing when the last solve
  // finished); the fixings are undone, prices() and support() keep the
  // solve's. Each round is a dual simplex solve from the last basis.
  std::vector<int> Dive(std::chrono::steady_clock::time_point deadline);

  // Pricing passes and simplex iterations, over all solves.
  int passes() const { return passes_; }
  long long iterations() const { return iterations_; }
  // Candidates in the master.
  int num_columns() const { return static_cast<int>(candidate_of_column_.size()) - 1; }

 private:
  double Cost(PriceAscent::Bound bound, int id) const;
  // Simplex solves of the master until `next()` (between solves) returns
  // false, a solve fails, or the deadline.
  template <typename Next>
  Status Run(std::chrono::steady_clock::time_point deadline, Next next);
  // Adds each target's most negative reduced costs; returns how many entered.
  int Price();
  void Extract(PriceAscent::Bound bound);

  const CandidateSet& candidates_;
  std::unique_ptr<ClpSimplex> master_;
  double scale_ = 1.0;  // errors are divided by this
  // The program being solved: the columns' costs.
  PriceAscent::Bound bound_ = PriceAscent::Bound::kTotalError;
  std::vector<int> column_of_;            // per candidate, its master column or -1
  static constexpr int kShortfall = 0;    // the count row's shortfall column
  std::vector<int> candidate_of_column_;  // -1 for the shortfall
  std::vector<double> prices_;
  std::vector<double> count_prices_;
  std::vector<std::pair<int, double>> support_;
  double value_ = 0.0;
  double shortfall_ = 0.0;
  // The master's basis is dual feasible for the error program.
  bool dual_feasible_ = true;
  int passes_ = 0;
  long long iterations_ = 0;
};

}  // namespace foa::plugins
