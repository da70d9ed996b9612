// The LP relaxation's duals (lp_prices.h): each solve is checked by duality
// itself — its x is feasible for the relaxation and costs what the bound at
// its prices proves, so both are optimal — and against the brute-force
// optimum and PriceAscent's steps.
#include "lagrangian/lp_prices.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "foa/testing/assigner_conformance.h"
#include "foa/testing/brute_force.h"
#include "foa/testing/random_instances.h"

namespace foa::plugins {
namespace {

using Bound = PriceAscent::Bound;
using Clock = std::chrono::steady_clock;

// Checks that lp.support() is feasible for the relaxation — every sensor
// and target row at most 1, at least `num_tracks` tracks for the error —
// and returns its value: the tracks (kTrackCount) or the error.
double ExpectFeasible(const CandidateSet& candidates, const LpPrices& lp, Bound bound,
                      int num_tracks) {
  std::vector<double> load(candidates.num_sensors() + candidates.num_targets(), 0.0);
  double tracks = 0.0, error = 0.0;
  for (const auto& [id, x] : lp.support()) {
    const CandidateTrack& track = candidates[id];
    EXPECT_GT(x, 0.0);
    load[track.sensor_a] += x;
    load[track.sensor_b] += x;
    load[candidates.num_sensors() + track.target] += x;
    tracks += x;
    error += x * track.error;
  }
  for (double row : load) EXPECT_LE(row, 1.0 + 1e-7);
  if (bound == Bound::kTotalError) {
    EXPECT_GE(tracks, num_tracks - 1e-7);
  }
  return bound == Bound::kTrackCount ? tracks : error;
}

// Even seeds: random candidates (density 0.3); odd seeds: `scattered`.
CandidateSet MixedInstance(std::uint64_t seed, int num_sensors, int num_targets,
                           const testing::ScatteredCameraFamily& scattered) {
  return seed % 2 == 0 ? testing::RandomCandidates(num_sensors, num_targets, 0.3, seed)
                       : testing::ScatteredCameraCandidates(scattered, seed);
}

// The unrounded bound at `prices`: U(y), or L_n(y) for n = num_tracks.
double BoundAt(const CandidateSet& candidates, Bound bound, int num_tracks,
               const std::vector<double>& prices) {
  return PriceAscent(candidates, bound, num_tracks, prices).value();
}

TEST(LpPricesTest, DualsMeetTheRelaxationsOptimum) {
  int tighter = 0, instances = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CandidateSet candidates =
        MixedInstance(seed, 8 + static_cast<int>(seed % 5), 4 + static_cast<int>(seed % 3),
                      {.num_targets = 8, .num_cameras = 16, .threshold = 0.15});
    const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(candidates);
    const int n = optimum.num_tracks;
    LpPrices lp(candidates);

    // The count: x feasible, sum x_t = U(y), so both are the LP optimum.
    ASSERT_EQ(lp.Solve(Bound::kTrackCount, 0, Clock::time_point::max()),
              LpPrices::Status::kOptimal);
    const double most = ExpectFeasible(candidates, lp, Bound::kTrackCount, 0);
    EXPECT_NEAR(BoundAt(candidates, Bound::kTrackCount, n, lp.prices()), most, 1e-7);
    EXPECT_NEAR(lp.value(), most, 1e-7);
    EXPECT_GE(*EvaluateCertificate(candidates, {.count_prices = lp.prices()}, n).upper_bound, n);

    // The error at the optimal count: sum e_t x_t = L_n(y), no shortfall.
    ASSERT_EQ(lp.Solve(Bound::kTotalError, n, Clock::time_point::max()),
              LpPrices::Status::kOptimal);
    EXPECT_NEAR(lp.shortfall(), 0.0, 1e-9);
    const double least = ExpectFeasible(candidates, lp, Bound::kTotalError, n);
    const double bound = BoundAt(candidates, Bound::kTotalError, n, lp.prices());
    EXPECT_NEAR(bound, least, 1e-7 * (1.0 + least));
    const double proven =
        *EvaluateCertificate(candidates, {.error_prices = lp.prices()}, n).lower_bound;
    EXPECT_LE(proven, optimum.total_error + testing::ErrorSlack(optimum.total_error));

    // At least as tight as PriceAscent's steps toward the optimum.
    PriceAscent ascent(candidates, Bound::kTotalError, n);
    for (int i = 0; i < 300 && ascent.Step(optimum.total_error); ++i) {
    }
    EXPECT_GE(bound, ascent.best_value() - 1e-9);
    tighter += bound > ascent.best_value() + 1e-9;
    ++instances;
  }
  std::cout << "LP duals: tighter than 300 price steps on " << tighter << " of " << instances
            << " instances\n";
}

TEST(LpPricesTest, AShortfallsDualsProveTheCountProgramsBound) {
  // At a shortfall the error program's duals over a missing track's cost
  // prove the count program's bound: floor U(y) is its optimum's floor.
  int short_of_goal = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CandidateSet candidates =
        MixedInstance(seed, 6 + static_cast<int>(seed % 4), 6 + static_cast<int>(seed % 3),
                      {.num_targets = 10, .num_cameras = 12, .threshold = 0.1});
    const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(candidates);
    LpPrices lp(candidates);
    ASSERT_EQ(lp.Solve(Bound::kTrackCount, 0, Clock::time_point::max()),
              LpPrices::Status::kOptimal);
    EXPECT_TRUE(lp.count_prices().empty());
    const double count_optimum = lp.value();
    const long long proven =
        *EvaluateCertificate(candidates, {.count_prices = lp.prices()}, 0).upper_bound;
    const int goal = candidates.num_targets();
    ASSERT_EQ(lp.Solve(Bound::kTotalError, goal, Clock::time_point::max()),
              LpPrices::Status::kOptimal);
    if (lp.shortfall() <= LpPrices::kIntegral) {
      EXPECT_TRUE(lp.count_prices().empty());
      continue;
    }
    ++short_of_goal;
    const double shortfall = lp.shortfall();
    const std::vector<double> count_prices = lp.count_prices();
    // At the optimum's count the LP holds every track: no count prices.
    ASSERT_EQ(lp.Solve(Bound::kTotalError, optimum.num_tracks, Clock::time_point::max()),
              LpPrices::Status::kOptimal);
    EXPECT_TRUE(lp.count_prices().empty());
    // The error program's most tracks, goal - shortfall, are the count
    // program's, and its count prices prove what the count program's do.
    EXPECT_NEAR(goal - shortfall, count_optimum, 1e-6);
    const CertifiedBounds bounds =
        EvaluateCertificate(candidates, {.count_prices = count_prices}, optimum.num_tracks);
    EXPECT_EQ(*bounds.upper_bound, proven);
    EXPECT_GE(*bounds.upper_bound, optimum.num_tracks);
  }
  std::cout << "error programs short of every target: " << short_of_goal << " of 30\n";
  EXPECT_GE(short_of_goal, 10);
}

TEST(LpPricesTest, PricesOfASolveCutShortStillProveValidBounds) {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(10, 5, 0.4, seed);
    const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(candidates);
    LpPrices lp(candidates);
    // A deadline already past stops the simplex after its first iteration.
    const auto past = Clock::now() - std::chrono::seconds(1);
    for (Bound bound : {Bound::kTrackCount, Bound::kTotalError}) {
      EXPECT_NE(lp.Solve(bound, optimum.num_tracks, past), LpPrices::Status::kFailed);
      for (double price : lp.prices()) EXPECT_TRUE(price >= 0 && std::isfinite(price));
      const CertifiedBounds bounds = EvaluateCertificate(
          candidates, {.count_prices = lp.prices(), .error_prices = lp.prices()},
          optimum.num_tracks);
      EXPECT_GE(*bounds.upper_bound, optimum.num_tracks) << "seed " << seed;
      EXPECT_LE(*bounds.lower_bound, optimum.total_error + testing::ErrorSlack(optimum.total_error))
          << "seed " << seed;
    }
  }
}

TEST(LpPricesTest, TheNearestFamilysRelaxationIsNearlyIntegral) {
  // The 100-target instance of `foa bench assign`: its LP optimum, 0.53133,
  // is within 0.04 % of the exact optimum, 0.53154 (`exact`), and the dive
  // from it is a packing of all 100 targets.
  const CandidateSet candidates = testing::NearestSensorCandidates(100, 20, /*seed=*/1);
  LpPrices lp(candidates);
  ASSERT_EQ(lp.Solve(Bound::kTotalError, 100, Clock::time_point::max()),
            LpPrices::Status::kOptimal);
  const double bound =
      *EvaluateCertificate(candidates, {.error_prices = lp.prices()}, 100).lower_bound;
  EXPECT_NEAR(bound, 0.53133, 1e-5);
  EXPECT_LE(bound, 0.53155);
  // Priced columns only: most candidates never enter the master.
  EXPECT_LT(lp.num_columns(), candidates.size() / 4);
  const std::vector<int> dive = lp.Dive(Clock::time_point::max());
  std::string why;
  EXPECT_TRUE(IsPacking(candidates, dive, &why)) << why;
  EXPECT_EQ(dive.size(), 100u);
  // The dive undoes its fixings: the relaxation solves to its optimum again.
  ASSERT_EQ(lp.Solve(Bound::kTotalError, 100, Clock::time_point::max()),
            LpPrices::Status::kOptimal);
  EXPECT_NEAR(lp.value(), 0.53133, 1e-5);
}

}  // namespace
}  // namespace foa::plugins
