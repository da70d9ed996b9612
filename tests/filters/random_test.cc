// The particle filter's random draws (filters/src/internal/random.h).
#include "internal/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

namespace foa::filters::internal {
namespace {

TEST(MersenneTwister64Test, IsStdMt19937_64BitForBit) {
  // 5000 draws span 16 state refreshes of 312 words.
  for (std::uint64_t seed : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{5489},
                             std::uint64_t{0x0123456789abcdef}, ~std::uint64_t{0}}) {
    std::mt19937_64 reference(seed);
    MersenneTwister64 engine(seed);
    for (int i = 0; i < 5000; ++i)
      ASSERT_EQ(engine(), reference()) << "seed " << seed << " draw " << i;
  }
  // The standard's check value: the 10000th draw of a default-seeded engine.
  MersenneTwister64 engine;
  for (int i = 1; i < 10000; ++i) engine();
  EXPECT_EQ(engine(), 9981545732273789042ULL);
}

TEST(StreamSeedTest, StreamsOfOneSeedAreDistinct) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t stream = 0; stream < 10000; ++stream) seen.insert(StreamSeed(7, stream));
  EXPECT_EQ(seen.size(), 10000u);
  EXPECT_NE(StreamSeed(7, 0), StreamSeed(8, 0));
}

// P(|Z| > a) for a standard normal Z.
double TwoSidedTail(double a) { return std::erfc(a / std::sqrt(2.0)); }

TEST(NormalSamplerTest, MomentsAndTailsOfAMillionDraws) {
  // Each check allows 5 standard errors of its estimate: mean 1/sqrt(n),
  // variance sqrt(2/n), a frequency sqrt(p (1 - p) / n).
  constexpr int n = 1000000;
  MersenneTwister64 rng(31);
  NormalSampler normal;
  double sum = 0.0;
  double sum_of_squares = 0.0;
  double sum_of_fourth_powers = 0.0;
  // |z| > 1: the fast path and the wedges. (2, 3]: the upper layers'
  // wedges. > 3.6541528853610088: only the tail algorithm reaches it.
  int beyond_one = 0;
  int two_to_three = 0;
  int tail = 0;
  for (int i = 0; i < n; ++i) {
    const double z = normal(rng);
    sum += z;
    sum_of_squares += z * z;
    sum_of_fourth_powers += z * z * z * z;
    beyond_one += std::abs(z) > 1.0;
    two_to_three += std::abs(z) > 2.0 && std::abs(z) <= 3.0;
    tail += std::abs(z) > 3.6541528853610088;
  }
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum_of_squares / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum_of_fourth_powers / n, 3.0, 5.0 * std::sqrt(96.0 / n));  // Var z^4 = 105 - 9
  auto expect_frequency = [n](int count, double p, const char* what) {
    EXPECT_NEAR(static_cast<double>(count) / n, p, 5.0 * std::sqrt(p * (1 - p) / n)) << what;
  };
  expect_frequency(beyond_one, TwoSidedTail(1.0), "|z| > 1");
  expect_frequency(two_to_three, TwoSidedTail(2.0) - TwoSidedTail(3.0), "2 < |z| <= 3");
  expect_frequency(tail, TwoSidedTail(3.6541528853610088), "tail");
}

TEST(NormalSamplerTest, KolmogorovSmirnovDistanceIsSmall) {
  // sqrt(n) D_n exceeds 1.95 with probability 0.001 for exact normals.
  constexpr int n = 100000;
  MersenneTwister64 rng(32);
  NormalSampler normal;
  std::vector<double> draws(n);
  for (double& z : draws) z = normal(rng);
  std::sort(draws.begin(), draws.end());
  double distance = 0.0;
  for (int i = 0; i < n; ++i) {
    const double cdf = 0.5 * std::erfc(-draws[i] / std::sqrt(2.0));
    distance = std::max({distance, (i + 1.0) / n - cdf, cdf - static_cast<double>(i) / n});
  }
  EXPECT_LT(std::sqrt(n) * distance, 1.95);
}

}  // namespace
}  // namespace foa::filters::internal
