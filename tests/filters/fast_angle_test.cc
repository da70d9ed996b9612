// The particle filter's bearing residual (filters/src/internal/fast_angle.h).
#include "internal/fast_angle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "foa/testing/random_instances.h"

namespace foa::filters::internal {
namespace {

using ::foa::testing::Uniform01;

// The reference: the wrapped bearing residual's magnitude through atan2.
double ReferenceAngle(double direction, double dx, double dy) {
  return std::abs(WrapAngle(std::atan2(dy, dx) - direction));
}

TEST(AngleBetweenTest, MatchesAtan2Everywhere) {
  std::mt19937_64 rng(41);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double direction = -kPi + kTwoPi * Uniform01(rng);
    // Offsets at every angle to the direction, most of them near 0 and near
    // pi (a bearing's likely and its wrapped residuals), over 12 decades.
    double relative = -kPi + kTwoPi * Uniform01(rng);
    if (i % 3 == 0) relative *= 1e-4;
    if (i % 3 == 1) relative = kPi - 1e-4 * Uniform01(rng);
    const double length = std::pow(10.0, -6.0 + 12.0 * Uniform01(rng));
    const double dx = length * std::cos(direction + relative);
    const double dy = length * std::sin(direction + relative);
    const double angle = AngleBetween(std::cos(direction), std::sin(direction), dx, dy);
    const double error = std::abs(angle - ReferenceAngle(direction, dx, dy));
    worst = std::max(worst, error);
    ASSERT_LE(error, 5e-12) << "direction " << direction << " offset (" << dx << ", " << dy << ")";
  }
  std::printf("worst |AngleBetween - atan2| = %.2e rad\n", worst);
}

TEST(AngleBetweenTest, HandComputedValues) {
  // Along u: 0. Opposite: pi. Perpendicular either side: pi/2. 45 degrees.
  EXPECT_EQ(AngleBetween(1.0, 0.0, 5.0, 0.0), 0.0);
  EXPECT_NEAR(AngleBetween(1.0, 0.0, -5.0, 0.0), kPi, 1e-15);
  EXPECT_NEAR(AngleBetween(1.0, 0.0, 0.0, 2.0), kPi / 2, 1e-15);
  EXPECT_NEAR(AngleBetween(1.0, 0.0, 0.0, -2.0), kPi / 2, 1e-15);
  EXPECT_NEAR(AngleBetween(0.0, 1.0, 1.0, 1.0), kPi / 4, 1e-15);
  // The bearing -pi + 0.01 against a direction of pi - 0.01: 0.02 across the cut.
  EXPECT_NEAR(AngleBetween(std::cos(kPi - 0.01), std::sin(kPi - 0.01), std::cos(-kPi + 0.01),
                           std::sin(-kPi + 0.01)),
              0.02, 5e-12);
  // A particle on the sensor: no direction, angle 0 (as std::atan2(0, 0)).
  EXPECT_EQ(AngleBetween(0.6, 0.8, 0.0, 0.0), 0.0);
}

}  // namespace
}  // namespace foa::filters::internal
