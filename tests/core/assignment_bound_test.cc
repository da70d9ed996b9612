// The sensor-price certificates of assignment_bound.h: hand-computed values,
// and validity against exhaustive search for any prices.
#include "foa/assignment_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "foa/candidate_components.h"
#include "foa/testing/random_instances.h"

namespace foa {
namespace {

// Three sensors, two targets: every two candidates of different targets
// share a sensor, so one track at most, the best of error 1.
CandidateSet Triangle() {
  return CandidateSet(3, 2, {{0, 1, 0, 1.0}, {1, 2, 1, 2.0}, {0, 2, 0, 5.0}});
}

TEST(EvaluateCertificateTest, ZeroPricesGiveTheTrivialBounds) {
  const CandidateSet candidates = Triangle();
  const CertifiedBounds bounds =
      EvaluateCertificate(candidates, {.count_prices = {0, 0, 0}, .error_prices = {0, 0, 0}}, 1);
  EXPECT_EQ(bounds.upper_bound, 2);              // both targets have candidates
  ASSERT_TRUE(bounds.lower_bound.has_value());   // the least m_k: target 0's error 1,
  EXPECT_NEAR(*bounds.lower_bound, 1.0, 1e-12);  // less the rounding margin
  EXPECT_LE(*bounds.lower_bound, 1.0);
}

TEST(EvaluateCertificateTest, HalfPricesProveOneTrack) {
  // U = 3/2 + sum_k max(0, 1 - 1) = 1.5, floored to 1: the optimum.
  const CertifiedBounds bounds =
      EvaluateCertificate(Triangle(), {.count_prices = {0.5, 0.5, 0.5}}, 1);
  EXPECT_EQ(bounds.upper_bound, 1);
  EXPECT_FALSE(bounds.lower_bound.has_value());
}

TEST(EvaluateCertificateTest, ErrorBoundByHand) {
  // Target 0 errors 1 on (0,1); target 1 errors 1 on (0,2) and 4 on (2,3).
  // Both tracked: (0,1) and (2,3), 1 + 4 = 5.
  const CandidateSet candidates(4, 2, {{0, 1, 0, 1.0}, {0, 2, 1, 1.0}, {2, 3, 1, 4.0}});
  // y = (3, 0, 0, 0): m_0 = 1 + 3 = 4, m_1 = min(1 + 3, 4) = 4; L_2 = 8 - 3 = 5.
  const CertifiedBounds bounds = EvaluateCertificate(candidates, {.error_prices = {3, 0, 0, 0}}, 2);
  ASSERT_TRUE(bounds.lower_bound.has_value());
  EXPECT_NEAR(*bounds.lower_bound, 5.0, 1e-12);
  EXPECT_LE(*bounds.lower_bound, 5.0);
  // Without prices only each target's best: 1 + 1.
  EXPECT_NEAR(*EvaluateCertificate(candidates, {.error_prices = {0, 0, 0, 0}}, 2).lower_bound, 2.0,
              1e-12);
}

// The most tracks, and for each count n the least error of a packing with
// exactly n tracks (+inf where none), by exhaustive search.
struct Exhaustive {
  int most = 0;
  std::vector<double> least_error_with;  // index: count
};

Exhaustive SearchAll(const CandidateSet& candidates) {
  Exhaustive result;
  result.least_error_with.assign(candidates.num_targets() + 1,
                                 std::numeric_limits<double>::infinity());
  std::vector<bool> busy(candidates.num_sensors(), false);
  std::function<void(int, int, double)> search = [&](int target, int count, double error) {
    if (target == candidates.num_targets()) {
      result.most = std::max(result.most, count);
      result.least_error_with[count] = std::min(result.least_error_with[count], error);
      return;
    }
    search(target + 1, count, error);
    for (int id : candidates.of_target(target)) {
      const CandidateTrack& t = candidates[id];
      if (busy[t.sensor_a] || busy[t.sensor_b]) continue;
      busy[t.sensor_a] = busy[t.sensor_b] = true;
      search(target + 1, count + 1, error + t.error);
      busy[t.sensor_a] = busy[t.sensor_b] = false;
    }
  };
  search(0, 0, 0.0);
  return result;
}

TEST(EvaluateCertificateTest, AnyPricesGiveValidBounds) {
  std::mt19937_64 rng(17);
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(
        5 + static_cast<int>(seed % 4), 3 + static_cast<int>(seed % 2), 0.35, seed);
    const Exhaustive truth = SearchAll(candidates);
    for (int trial = 0; trial < 5; ++trial) {
      Certificate certificate;
      for (int s = 0; s < candidates.num_sensors(); ++s) {
        certificate.count_prices.push_back(testing::Uniform01(rng));
        certificate.error_prices.push_back(2.0 * testing::Uniform01(rng));
      }
      for (int n = 0; n <= truth.most; ++n) {
        const CertifiedBounds bounds = EvaluateCertificate(candidates, certificate, n);
        EXPECT_GE(*bounds.upper_bound, truth.most) << "seed " << seed;
        // The least error over packings with at least n tracks.
        double least = std::numeric_limits<double>::infinity();
        for (int m = n; m <= truth.most; ++m) least = std::min(least, truth.least_error_with[m]);
        EXPECT_LE(*bounds.lower_bound, least + 1e-12) << "seed " << seed << ", n " << n;
      }
    }
  }
}

TEST(PriceAscentTest, StepsImproveTheBoundAndStayValid) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(7, 4, 0.3, seed);
    const Exhaustive truth = SearchAll(candidates);
    const double least = truth.least_error_with[truth.most];
    PriceAscent count(candidates, PriceAscent::Bound::kTrackCount, truth.most);
    PriceAscent error(candidates, PriceAscent::Bound::kTotalError, truth.most);
    const double count_start = count.best_value();
    const double error_start = error.best_value();
    for (int i = 0; i < 300 && count.Step(truth.most); ++i) {
    }
    for (int i = 0; i < 300 && error.Step(least); ++i) {
    }
    EXPECT_LE(count.best_value(), count_start);
    EXPECT_GE(error.best_value(), error_start);
    const CertifiedBounds bounds = EvaluateCertificate(
        candidates, {.count_prices = count.best_prices(), .error_prices = error.best_prices()},
        truth.most);
    EXPECT_GE(*bounds.upper_bound, truth.most);
    EXPECT_LE(*bounds.lower_bound, least + 1e-12);
  }
}

TEST(PriceAscentTest, ClosesTheTriangleGaps) {
  // The count LP of the triangle is 1.5 at y = 1/2: floor 1, the optimum.
  const CandidateSet candidates = Triangle();
  PriceAscent count(candidates, PriceAscent::Bound::kTrackCount, 1);
  while (std::floor(count.best_value() + 1e-9) > 1 && count.Step(1)) {
  }
  EXPECT_EQ(EvaluateCertificate(candidates, {.count_prices = count.best_prices()}, 1).upper_bound,
            1);
}

TEST(EvaluateCertificateTest, FloorsTheCountOfEachComponentAlone) {
  // Two triangles apart: half prices give 1.5 each. Floored apart, 1 + 1;
  // floored together, 3.
  const CandidateSet two(6, 4,
                         {{0, 1, 0, 1.0},
                          {1, 2, 1, 2.0},
                          {0, 2, 0, 5.0},
                          {3, 4, 2, 1.0},
                          {4, 5, 3, 2.0},
                          {3, 5, 2, 5.0}});
  const Certificate half{.count_prices = std::vector<double>(6, 0.5)};
  EXPECT_EQ(EvaluateCertificate(two, half, 2).upper_bound, 2);
}

TEST(ReducedCostFixingTest, ByHandOnTheTriangle) {
  const CandidateSet candidates = Triangle();
  // Half prices: U = 1.5 and every r_t = 0, so each candidate may be in a
  // packing of one track, none in one of two.
  const std::vector<double> half(3, 0.5);
  EXPECT_EQ(CandidatesReachingCount(candidates, half, 1), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(CandidatesReachingCount(candidates, half, 2).empty());
  // y = 0, one track: m_0 = 1, m_1 = 2, L_1 = 1, and candidate t's bound is
  // 1 + error_t - min(m_k, 1): 1, 2 and 5. Within error 2 the third is out.
  const std::vector<double> zero(3, 0.0);
  EXPECT_EQ(CandidatesWithinError(candidates, zero, 1, 2.0), (std::vector<int>{0, 1}));
  EXPECT_EQ(CandidatesWithinError(candidates, zero, 1, 5.0), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(CandidatesWithinError(candidates, zero, 1, 0.99), (std::vector<int>{}));
}

// Calls visit(ids, error) for every packing, the empty one included.
void ForEachPacking(const CandidateSet& candidates,
                    const std::function<void(const std::vector<int>&, double)>& visit) {
  std::vector<bool> busy(candidates.num_sensors(), false);
  std::vector<int> ids;
  std::function<void(int, double)> search = [&](int target, double error) {
    if (target == candidates.num_targets()) {
      visit(ids, error);
      return;
    }
    search(target + 1, error);
    for (int id : candidates.of_target(target)) {
      const CandidateTrack& t = candidates[id];
      if (busy[t.sensor_a] || busy[t.sensor_b]) continue;
      busy[t.sensor_a] = busy[t.sensor_b] = true;
      ids.push_back(id);
      search(target + 1, error + t.error);
      ids.pop_back();
      busy[t.sensor_a] = busy[t.sensor_b] = false;
    }
  };
  search(0, 0.0);
}

// Every packing that reaches the count, or the count and the error, uses
// only kept candidates: for random prices, and for the prices of price
// steps, which must also leave some candidates out.
TEST(ReducedCostFixingTest, KeepsEveryCandidateOfEveryGoodPacking) {
  std::mt19937_64 rng(23);
  std::size_t kept_by_steps = 0, candidates_seen = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(
        6 + static_cast<int>(seed % 3), 3 + static_cast<int>(seed % 2), 0.4, seed);
    const Exhaustive truth = SearchAll(candidates);
    if (truth.most == 0) continue;
    const double least = truth.least_error_with[truth.most];
    PriceAscent count(candidates, PriceAscent::Bound::kTrackCount, truth.most);
    PriceAscent error(candidates, PriceAscent::Bound::kTotalError, truth.most);
    for (int i = 0; i < 300 && count.Step(truth.most); ++i) {
    }
    for (int i = 0; i < 300 && error.Step(least); ++i) {
    }
    std::vector<std::vector<double>> count_prices = {count.best_prices()};
    std::vector<std::vector<double>> error_prices = {error.best_prices()};
    for (int trial = 0; trial < 4; ++trial) {
      count_prices.emplace_back();
      error_prices.emplace_back();
      for (int s = 0; s < candidates.num_sensors(); ++s) {
        count_prices.back().push_back(testing::Uniform01(rng));
        error_prices.back().push_back(2.0 * testing::Uniform01(rng));
      }
    }
    for (int n = 1; n <= truth.most; ++n) {
      // Packings within half of the least error over at least n tracks.
      double within = std::numeric_limits<double>::infinity();
      for (int m = n; m <= truth.most; ++m) within = std::min(within, truth.least_error_with[m]);
      within *= 1.5;
      for (std::size_t p = 0; p < count_prices.size(); ++p) {
        std::vector<bool> reach(candidates.size(), false), fit(candidates.size(), false);
        for (int id : CandidatesReachingCount(candidates, count_prices[p], n)) reach[id] = true;
        for (int id : CandidatesWithinError(candidates, error_prices[p], n, within)) {
          fit[id] = true;
        }
        ForEachPacking(candidates, [&](const std::vector<int>& ids, double total) {
          if (static_cast<int>(ids.size()) < n) return;
          for (int id : ids) {
            EXPECT_TRUE(reach[id]) << "seed " << seed << ", n " << n << ", candidate " << id;
            if (total <= within) {
              EXPECT_TRUE(fit[id]) << "seed " << seed << ", n " << n << ", candidate " << id;
            }
          }
        });
        if (p == 0 && n == truth.most) {
          kept_by_steps += std::count(fit.begin(), fit.end(), true);
          candidates_seen += candidates.size();
        }
      }
    }
  }
  EXPECT_LT(kept_by_steps, candidates_seen);
}

TEST(CandidateComponentsTest, SplitsAndRenumbersInOrder) {
  // Targets 0 and 2 share sensor 1; target 1 uses sensors 3, 4; sensor 5
  // and target 3 have no candidates.
  const CandidateSet candidates(6, 4, {{3, 4, 1, 0.5}, {0, 1, 0, 1.0}, {1, 2, 2, 2.0}});
  std::vector<int> of_sensor, of_target;
  EXPECT_EQ(LabelComponents(candidates, &of_sensor, &of_target), 2);
  EXPECT_EQ(of_sensor, (std::vector<int>{0, 0, 0, 1, 1, -1}));
  EXPECT_EQ(of_target, (std::vector<int>{0, 1, 0, -1}));
  const std::vector<CandidateComponent> parts = SplitIntoComponents(candidates);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].sensors, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(parts[0].targets, (std::vector<int>{0, 2}));
  EXPECT_EQ(parts[0].candidate_ids, (std::vector<int>{1, 2}));
  EXPECT_EQ(parts[0].candidates[1].sensor_a, 1);
  EXPECT_EQ(parts[0].candidates[1].target, 1);
  EXPECT_EQ(parts[1].sensors, (std::vector<int>{3, 4}));
  EXPECT_EQ(parts[1].candidates[0].sensor_a, 0);
  EXPECT_EQ(parts[1].candidates[0].error, 0.5);
}

}  // namespace
}  // namespace foa
