#include "foa/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "foa/testing/random_instances.h"

namespace foa {
namespace {

using ::foa::testing::Uniform01;

// The distance between two angles on the circle, in [0, pi].
double CircleDistance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), kTwoPi);
  return std::min(d, kTwoPi - d);
}

TEST(WrapAngleTest, LeavesAnglesInRangeUnchangedBitForBit) {
  const double in_range[] = {-kPi,
                             -3.0,
                             -1.0,
                             -1e-300,
                             -0.0,
                             0.0,
                             1e-300,
                             0.1,
                             1.0,
                             3.0,
                             std::nextafter(kPi, 0.0),
                             std::nextafter(-kPi, 0.0)};
  for (double angle : in_range) EXPECT_EQ(WrapAngle(angle), angle) << angle;

  std::mt19937_64 rng(11);
  for (int i = 0; i < 10000; ++i) {
    const double angle = -kPi + kTwoPi * Uniform01(rng);
    if (angle >= kPi) continue;
    ASSERT_EQ(WrapAngle(angle), angle) << angle;
  }
}

TEST(WrapAngleTest, PiMapsToMinusPi) {
  // [-pi, pi) is half open: +pi is the same direction as -pi.
  EXPECT_EQ(WrapAngle(kPi), -kPi);
  EXPECT_EQ(WrapAngle(-kPi), -kPi);
}

TEST(WrapAngleTest, JustOutsideTheCutWrapsToTheOtherSide) {
  // One ulp below -pi is one ulp short of a half turn the other way: just
  // below +pi, and never +pi itself.
  const double below = WrapAngle(std::nextafter(-kPi, -10.0));
  EXPECT_LT(below, kPi);
  EXPECT_GT(below, kPi - 1e-15);
  // One ulp above pi is just above -pi.
  const double above = WrapAngle(std::nextafter(kPi, 10.0));
  EXPECT_GE(above, -kPi);
  EXPECT_LT(above, -kPi + 1e-15);
}

TEST(WrapAngleTest, MultiplesOfTwoPiGoToZero) {
  for (int k = -20; k <= 20; ++k) {
    // k * kTwoPi is rounded, so the result is within a few ulps of 0.
    EXPECT_NEAR(WrapAngle(k * kTwoPi), 0.0, 1e-13) << k;
    EXPECT_NEAR(WrapAngle(k * kTwoPi + 0.5), 0.5, 1e-13) << k;
    EXPECT_NEAR(WrapAngle(k * kTwoPi - 0.5), -0.5, 1e-13) << k;
  }
}

TEST(WrapAngleTest, OddMultiplesOfPiLandOnTheCut) {
  for (int k = -10; k <= 10; ++k) {
    const double wrapped = WrapAngle((2 * k + 1) * kPi);
    EXPECT_GE(wrapped, -kPi);
    EXPECT_LT(wrapped, kPi);
    EXPECT_NEAR(std::abs(wrapped), kPi, 1e-13) << k;
  }
}

TEST(WrapAngleTest, HandComputedValues) {
  // 3 pi / 2 is a quarter turn clockwise: -pi / 2.
  EXPECT_NEAR(WrapAngle(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(WrapAngle(-1.5 * kPi), 0.5 * kPi, 1e-15);
  // 7 = 2 pi + 0.71681469...; -7 = -2 pi - 0.71681469...
  EXPECT_NEAR(WrapAngle(7.0), 7.0 - kTwoPi, 1e-15);
  EXPECT_NEAR(WrapAngle(-7.0), kTwoPi - 7.0, 1e-15);
  // 10 = 2 * 2 pi - 2.5663706...
  EXPECT_NEAR(WrapAngle(10.0), 10.0 - 2 * kTwoPi, 1e-14);
}

TEST(WrapAngleTest, LargeAngles) {
  // 10^6 turns plus a quarter radian. The input itself is rounded to the
  // ulp of 6.3e6, about 9.3e-10.
  EXPECT_NEAR(WrapAngle(1e6 * kTwoPi + 0.25), 0.25, 2e-9);
  EXPECT_NEAR(WrapAngle(-1e6 * kTwoPi - 0.25), -0.25, 2e-9);
  for (double huge : {1e10, -1e10, 1e300, -1e300, std::numeric_limits<double>::max()}) {
    const double wrapped = WrapAngle(huge);
    EXPECT_GE(wrapped, -kPi) << huge;
    EXPECT_LT(wrapped, kPi) << huge;
  }
}

TEST(WrapAngleTest, RandomAnglesStayInRangeAndKeepTheirDirection) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 20000; ++i) {
    const double base = -kPi + kTwoPi * Uniform01(rng);
    const int turns = static_cast<int>(rng() % 2001) - 1000;
    const double angle = base + turns * kTwoPi;
    const double wrapped = WrapAngle(angle);
    ASSERT_GE(wrapped, -kPi) << angle;
    ASSERT_LT(wrapped, kPi) << angle;
    // |angle| < 6300 carries a rounding error of about 1e-12.
    ASSERT_LT(CircleDistance(wrapped, base), 1e-11) << angle;
  }
}

TEST(WrapAngleTest, NonFiniteGivesNan) {
  EXPECT_TRUE(std::isnan(WrapAngle(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(WrapAngle(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(WrapAngle(-std::numeric_limits<double>::infinity())));
}

TEST(CrossTest, HandComputedValues) {
  // x cross y = +1 (counter-clockwise), y cross x = -1.
  EXPECT_EQ(Cross(Vec2(1, 0), Vec2(0, 1)), 1.0);
  EXPECT_EQ(Cross(Vec2(0, 1), Vec2(1, 0)), -1.0);
  // (2, 0) x (3, 3) = 2 * 3 - 0 * 3 = 6 = |a| |b| sin 45deg = 2 * 3 sqrt(2) / sqrt(2).
  EXPECT_EQ(Cross(Vec2(2, 0), Vec2(3, 3)), 6.0);
  // (1, 2) x (3, 4) = 1 * 4 - 2 * 3 = -2.
  EXPECT_EQ(Cross(Vec2(1, 2), Vec2(3, 4)), -2.0);
  // Parallel and anti-parallel vectors: 0.
  EXPECT_EQ(Cross(Vec2(1, 2), Vec2(2, 4)), 0.0);
  EXPECT_EQ(Cross(Vec2(1, 2), Vec2(-3, -6)), 0.0);
  EXPECT_EQ(Cross(Vec2(0, 0), Vec2(5, 7)), 0.0);
}

TEST(CrossTest, AntisymmetricBilinearAndSine) {
  std::mt19937_64 rng(3);
  auto random_vector = [&rng] { return Vec2(20 * Uniform01(rng) - 10, 20 * Uniform01(rng) - 10); };
  for (int i = 0; i < 1000; ++i) {
    const Vec2 a = random_vector();
    const Vec2 b = random_vector();
    const Vec2 c = random_vector();
    EXPECT_EQ(Cross(a, b), -Cross(b, a));
    EXPECT_EQ(Cross(a, a), 0.0);
    EXPECT_NEAR(Cross(a, b + c), Cross(a, b) + Cross(a, c), 1e-12);
    EXPECT_NEAR(Cross(2.5 * a, b), 2.5 * Cross(a, b), 1e-12);
    // |a| |b| sin(angle from a to b), the angle measured counter-clockwise.
    const double angle = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
    EXPECT_NEAR(Cross(a, b), a.norm() * b.norm() * std::sin(angle), 1e-11);
  }
}

}  // namespace
}  // namespace foa
