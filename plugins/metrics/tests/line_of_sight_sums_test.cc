// The particle-expected metric's SIMD kernel: every instruction-set level
// gives the same bits as the portable one, and the sums equal a scalar
// oracle's, with particles that have no defined measurement (at the sensor,
// beyond double range, 1 / r^4 overflowing) inside full vectors as well as
// in the tail.
#include "metrics/line_of_sight_sums.h"

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace foa::plugins::internal {
namespace {

struct Cloud {
  std::vector<double> positions;  // x0 y0 x1 y1 ...
  std::vector<double> weights;
};

// `count` particles in a 10 m square around a sensor at the origin, every
// fifth one replaced by one that has no defined measurement there.
Cloud MixedCloud(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  std::uniform_real_distribution<double> weight(0.5, 1.0);
  Cloud cloud;
  for (int p = 0; p < count; ++p) {
    double x = coordinate(rng), y = coordinate(rng);
    // At the sensor; r^2 overflowing; r^2 = 1e-160, so that a bearing's
    // w / r^4 overflows (a range's w / r^2 does not).
    if (p % 15 == 4) x = 0.0, y = 0.0;
    if (p % 15 == 9) x = 1e300, y = -1e300;
    if (p % 15 == 14) x = 1e-80, y = 0.0;
    cloud.positions.insert(cloud.positions.end(), {x, y});
    cloud.weights.push_back(weight(rng));
  }
  return cloud;
}

// One particle at a time, the defined ones only, in index order.
LineOfSightSums Oracle(SensorKind kind, double sx, double sy, const Cloud& cloud) {
  LineOfSightSums sums;
  for (std::size_t p = 0; p < cloud.weights.size(); ++p) {
    const double dx = cloud.positions[2 * p] - sx;
    const double dy = cloud.positions[2 * p + 1] - sy;
    const double r2 = dx * dx + dy * dy;
    if (!(r2 > 0) || !std::isfinite(r2)) continue;
    const double w = cloud.weights[p];
    const double scale = kind == SensorKind::kRange ? w / r2 : w / (r2 * r2);
    if (!std::isfinite(scale * dx * dx + scale * dy * dy)) continue;
    sums.xx += scale * dx * dx;
    sums.xy += scale * dx * dy;
    sums.yy += scale * dy * dy;
    sums.weight += w;
  }
  return sums;
}

std::vector<std::int64_t> Levels() {
  std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  std::sort(targets.begin(), targets.end(), std::greater<>());  // the portable one first
  return targets;
}

constexpr int kCounts[] = {1, 7, 8, 9, 15, 16, 17, 500, 1001};

TEST(SumLinesOfSight, MatchesTheOracleWithUndefinedParticlesAnywhere) {
  for (SensorKind kind : {SensorKind::kBearing, SensorKind::kRange}) {
    for (int count : kCounts) {
      const Cloud cloud = MixedCloud(count, 7 + count);
      const LineOfSightSums sums =
          SumLinesOfSight(kind, 0.0, 0.0, cloud.positions.data(), cloud.weights.data(), count);
      const LineOfSightSums expected = Oracle(kind, 0.0, 0.0, cloud);
      const double scale = std::abs(expected.xx) + std::abs(expected.yy);
      EXPECT_NEAR(sums.xx, expected.xx, 1e-13 * scale) << count;
      EXPECT_NEAR(sums.xy, expected.xy, 1e-13 * scale) << count;
      EXPECT_NEAR(sums.yy, expected.yy, 1e-13 * scale) << count;
      EXPECT_NEAR(sums.weight, expected.weight, 1e-13 * count) << count;
    }
  }
  // Only undefined particles: every sum is 0, the weight too.
  const Cloud at_sensor{{1.0, 2.0, 1.0, 2.0}, {0.5, 0.5}};
  const LineOfSightSums none = SumLinesOfSight(
      SensorKind::kBearing, 1.0, 2.0, at_sensor.positions.data(), at_sensor.weights.data(), 2);
  EXPECT_EQ(none.weight, 0.0);
  EXPECT_EQ(none.xx, 0.0);
}

TEST(SumLinesOfSight, EveryLevelGivesTheSameBits) {
  const std::vector<std::int64_t> levels = Levels();
  ASSERT_FALSE(levels.empty());
  std::printf("levels:");
  for (std::int64_t level : levels) std::printf(" %s", hwy::TargetName(level));
  std::printf("\n");
  for (SensorKind kind : {SensorKind::kBearing, SensorKind::kRange}) {
    for (int count : kCounts) {
      const Cloud cloud = MixedCloud(count, 100 + count);
      std::vector<double> reference;
      for (std::int64_t level : levels) {
        hwy::SetSupportedTargetsForTest(level);
        const LineOfSightSums s =
            SumLinesOfSight(kind, 0.0, 0.0, cloud.positions.data(), cloud.weights.data(), count);
        hwy::SetSupportedTargetsForTest(0);
        const std::vector<double> result{s.xx, s.xy, s.yy, s.weight};
        if (reference.empty()) reference = result;
        for (int i = 0; i < 4; ++i) {
          EXPECT_EQ(result[i], reference[i]) << hwy::TargetName(level) << ", count " << count;
        }
      }
    }
  }
}

}  // namespace
}  // namespace foa::plugins::internal
