// circle-1.42 (paper 3.3, Theorem 16): the circle fit, the swap procedure's
// cases, the per-target bound sqrt 2, the sum and the maximum against the
// optimum, other counts, and the preconditions.
#include "foa/plugins/circle/circle_assigner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "foa/measurement_information.h"
#include "foa/plugins/circle/circle_assignment.h"
#include "foa/plugins/circle/sensor_circle.h"
#include "foa/testing/assigner_conformance.h"
#include "plugins/geometric_instances.h"

namespace foa::plugins {
namespace {

using testing::GeometricInstance;
using testing::SensorsOnCircle;

const double kSqrt2 = std::sqrt(2.0);
constexpr double kSlack = 1e-12;

std::vector<Vec2> PositionsOf(const Scene& scene) {
  std::vector<Vec2> positions;
  for (const Sensor& sensor : scene.sensors) positions.push_back(sensor.position);
  return positions;
}

// ---------------------------------------------------------------- The fit

TEST(SensorCircleTest, FitsCentreRadiusAndOrderFromAShuffledList) {
  // 8 sensors on the circle of radius 5 about (1, 2), from 0.3 rad; sensor s
  // sits at slot order[s]. Counter-clockwise from sensor 0 (slot 3), sensor
  // s is (order[s] - 3) mod 8 slots on.
  const std::vector<int> order = {3, 0, 6, 1, 7, 2, 5, 4};
  const GeometricInstance instance = SensorsOnCircle(8, {}, 5.0, {1, 2}, 0.3, order);
  std::string why;
  const std::optional<SensorCircle> circle = FitSensorCircle(PositionsOf(instance.scene), &why);
  ASSERT_TRUE(circle.has_value()) << why;
  EXPECT_NEAR(circle->centre.x(), 1.0, 1e-12);
  EXPECT_NEAR(circle->centre.y(), 2.0, 1e-12);
  EXPECT_NEAR(circle->radius, 5.0, 1e-12);
  ASSERT_EQ(circle->num_sensors(), 8);
  for (int s = 0; s < 8; ++s) {
    const SensorCircle::Slot& slot = circle->slots[(order[s] - 3 + 8) % 8];
    EXPECT_EQ(slot.sensor, s);
    EXPECT_EQ(slot.position, instance.scene.sensors[s].position);
  }
}

TEST(SensorCircleTest, PreconditionsNameTheOffenderAndByHowMuch) {
  std::string why;
  // A count that is not 4n.
  const GeometricInstance six = SensorsOnCircle(6, {});
  EXPECT_FALSE(FitSensorCircle(PositionsOf(six.scene), &why));
  EXPECT_EQ(why,
            "circle-1.42 needs 4n range sensors, n >= 1, for sensors a quarter turn apart; got 6, "
            "and no equally spaced subset of them has 4n sensors");

  // Sensors 0 and 4 (opposite) moved 0.3 m outward on a circle of radius
  // 10 about (1, 2): the centroid stays, the mean radius is
  // 10 + 0.6 / 8 = 10.075, and sensor 0 is 0.3 - 0.075 = 0.225 m off it.
  GeometricInstance off = SensorsOnCircle(8, {}, 10.0, {1, 2});
  off.scene.sensors[0].position += Vec2(0.3, 0.0);
  off.scene.sensors[4].position -= Vec2(0.3, 0.0);
  EXPECT_FALSE(FitSensorCircle(PositionsOf(off.scene), &why));
  EXPECT_EQ(why,
            "circle-1.42 needs the sensors on a circle: sensor 0 is 0.225 m off the circle of "
            "radius 10.1 m about their centroid (1, 2) (tolerance 1e-6 of the radius)");

  // Sensors 1 and 5 (opposite) both turned 2 degrees on the circle: the
  // centroid and the radius stay; sensor 1 is 2 degrees, 10 * 2 pi / 180 =
  // 0.349 m, from its position 45 degrees on from sensor 0.
  GeometricInstance turned = SensorsOnCircle(8, {}, 10.0, {1, 2});
  for (int s : {1, 5}) {
    const double angle = kTwoPi * s / 8 + 2 * kPi / 180;
    turned.scene.sensors[s].position = Vec2(1, 2) + 10.0 * Vec2(std::cos(angle), std::sin(angle));
  }
  EXPECT_FALSE(FitSensorCircle(PositionsOf(turned.scene), &why));
  EXPECT_EQ(why,
            "circle-1.42 needs equally spaced sensors: sensor 1 is 2 degrees (0.349 m) from its "
            "equally spaced position, 45 degrees from sensor 0 (tolerance 1e-6 of the radius)");

  // Sensors 1 and 5 turned a whole slot, onto sensors 2 and 6: the centroid
  // and radius stay, every sensor is at an equally spaced position, but the
  // one at 45 degrees is empty.
  GeometricInstance shared = SensorsOnCircle(8, {}, 10.0, {1, 2});
  shared.scene.sensors[1].position = shared.scene.sensors[2].position;
  shared.scene.sensors[5].position = shared.scene.sensors[6].position;
  EXPECT_FALSE(FitSensorCircle(PositionsOf(shared.scene), &why));
  EXPECT_EQ(why,
            "circle-1.42 needs equally spaced sensors: no sensor is at the position 45 degrees "
            "from sensor 0, and two share another");
}

TEST(CircleAssignerTest, PreconditionFailuresReachTheResult) {
  // A target 0.5 m outside the circle of radius 10.
  const std::vector<Vec2> targets = {{0, 0}, {10.5, 0}};
  const GeometricInstance outside = SensorsOnCircle(8, targets, 10.0);
  AssignmentResult result = CircleAssigner().Solve(outside.Problem());
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_EQ(result.message,
            "circle-1.42 needs the targets inside the circle: target 1 is 0.5 m outside (radius "
            "10 m, tolerance 1e-6 of the radius)");
  EXPECT_EQ(result.num_tracks, 0);

  // A bearing sensor.
  GeometricInstance bearing = SensorsOnCircle(8, std::vector<Vec2>{{0, 0}}, 10.0);
  bearing.scene.sensors[5].kind = SensorKind::kBearing;
  result = CircleAssigner().Solve(bearing.Problem());
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_EQ(result.message, "circle-1.42 needs range sensors: sensor 5 is a bearing sensor");

  // Unequal spacing, as above, through the assigner.
  GeometricInstance turned = SensorsOnCircle(8, std::vector<Vec2>{{0, 0}}, 10.0);
  for (int s : {1, 5}) {
    const double angle = kTwoPi * s / 8 + 2 * kPi / 180;
    turned.scene.sensors[s].position = 10.0 * Vec2(std::cos(angle), std::sin(angle));
  }
  result = CircleAssigner().Solve(turned.Problem());
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_NE(result.message.find("sensor 1 is 2 degrees"), std::string::npos) << result.message;
}

// ---------------------------------------------------------------- The swap procedure

// One group on the unit circle: c1 = (1, 0), c2 = (0, 1), c3 = (-1, 0),
// c4 = (0, -1). (0.6, 0.6) sees c1, c2 at 157 degrees (vectors (0.4, -0.6)
// and (-0.6, 0.4): cos = -0.48 / 0.52), so it is in the lens A12; so is
// (0.5, 0.55) (174 degrees); their mirror images are in A34.
const std::array<Vec2, 4> kGroup = {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)};

double SineOf(int pair, const Vec2& target) {
  return SineOfAngle(kGroup[pair], target, kGroup[(pair + 1) % 4]);
}

struct SwapCase {
  const char* name;
  Vec2 first;
  Vec2 second;
  int first_pair;  // expected: 0 = (c1, c2), 1 = (c2, c3), 2 = (c3, c4), 3 = (c4, c1)
  int second_pair;
};

TEST(ResolveGroupTest, FollowsThePapersCases) {
  const SwapCase cases[] = {
      {"nothing defective: as assigned", {0, 0}, {0.1, -0.1}, 0, 2},
      {"t1 in A12, t2 in A34: swap targets", {0.6, 0.6}, {-0.6, -0.6}, 2, 0},
      {"t1 in A12, t2 good outside A12: swap targets", {0.6, 0.6}, {0, 0}, 2, 0},
      {"t1 in A12, t2 good inside A12: swap pairs", {0.6, 0.6}, {0.5, 0.55}, 3, 1},
      {"t1 good inside A34, t2 in A34: swap pairs", {-0.6, -0.6}, {-0.5, -0.55}, 3, 1},
      {"t1 on sensor c1, t2 in A12: the other pair swap", {1, 0}, {0.6, 0.6}, 1, 3},
  };
  for (const SwapCase& c : cases) {
    SCOPED_TRACE(c.name);
    const GroupChoice choice = ResolveGroup(kGroup, c.first, &c.second);
    EXPECT_EQ(choice.first_pair, c.first_pair);
    EXPECT_EQ(choice.second_pair, c.second_pair);
    // Good for both: error 1 / sin at most sqrt 2.
    EXPECT_LE(1 / SineOf(choice.first_pair, c.first), kSqrt2 * (1 + kSlack));
    EXPECT_LE(1 / SineOf(choice.second_pair, c.second), kSqrt2 * (1 + kSlack));
  }
  // A lone defective target moves to the opposite pair.
  const GroupChoice alone = ResolveGroup(kGroup, Vec2(0.6, 0.6), nullptr);
  EXPECT_EQ(alone.first_pair, 2);
  EXPECT_EQ(alone.second_pair, -1);
}

// ---------------------------------------------------------------- Against the optimum

// 4n sensors (n = 1..3) on a random circle, listed in random order, and 2n
// targets: most uniform in the disc, some just inside the rim.
GeometricInstance RandomCircleInstance(int groups, int targets, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double radius = 1 + 9 * testing::Uniform01(rng);
  const Vec2 centre(10 * testing::Uniform01(rng) - 5, 10 * testing::Uniform01(rng) - 5);
  const double start = kTwoPi * testing::Uniform01(rng);
  std::vector<int> order(4 * groups);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<Vec2> points = testing::RandomPointsInDisc(targets, radius, centre, rng);
  for (Vec2& p : points) {
    if (testing::Uniform01(rng) < 0.2) p = centre + 0.999 * radius * (p - centre).normalized();
  }
  return SensorsOnCircle(4 * groups, points, radius, centre, start, order);
}

TEST(CircleAssignerTest, EveryTargetWithinSqrtTwoSoTheSumAndMaxAre) {
  double worst_target = 0.0;
  double worst_sum = 1.0;
  double worst_max = 1.0;
  for (std::uint64_t seed = 0; seed < 36; ++seed) {
    const int groups = 1 + static_cast<int>(seed % 3);
    const GeometricInstance instance = RandomCircleInstance(groups, 2 * groups, seed);
    const AssignmentResult result = testing::SolveInstance(CircleAssigner(), instance);
    ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
    ASSERT_EQ(result.num_tracks, 2 * groups) << "seed " << seed;
    EXPECT_LE(result.max_error, kSqrt2 * (1 + kSlack)) << "seed " << seed;
    const AssignmentResult exact = testing::ExactOptimum(instance.candidates);
    const double min_max = testing::MinMaxErrorByBruteForce(instance.candidates);
    EXPECT_LE(result.total_error, kSqrt2 * exact.total_error * (1 + 1e-9)) << "seed " << seed;
    EXPECT_LE(result.max_error, kSqrt2 * min_max * (1 + kSlack)) << "seed " << seed;
    EXPECT_GE(exact.total_error, 2 * groups * (1 - 1e-9));  // no pair beats 1
    worst_target = std::max(worst_target, result.max_error);
    worst_sum = std::max(worst_sum, result.total_error / exact.total_error);
    worst_max = std::max(worst_max, result.max_error / min_max);
  }
  std::cout << "circle-1.42 over 36 instances: worst target error " << worst_target
            << " (bound sqrt 2 = " << kSqrt2 << "), worst sum ratio " << worst_sum
            << ", worst max ratio " << worst_max << "\n";
}

TEST(CircleAssignerTest, ManyGroupsOnPositionsStayWithinSqrtTwo) {
  // 4000 sensors and 2000 targets, straight through AssignOnCircle (every
  // pair as candidates would be 8 million per target).
  std::mt19937_64 rng(9);
  const int sensors = 4000;
  std::vector<Vec2> positions(sensors);
  for (int s = 0; s < sensors; ++s) {
    const double angle = 1.0 + kTwoPi * s / sensors;
    positions[s] = 50.0 * Vec2(std::cos(angle), std::sin(angle));
  }
  const std::vector<Vec2> targets = testing::RandomPointsInDisc(2000, 50.0, Vec2::Zero(), rng);
  std::string why;
  const std::optional<std::vector<SensorTriple>> tracks = AssignOnCircle(positions, targets, &why);
  ASSERT_TRUE(tracks.has_value()) << why;
  ASSERT_EQ(tracks->size(), 2000u);
  std::vector<bool> used(sensors, false);
  for (const SensorTriple& t : *tracks) {
    for (int s : {t.sensor_a, t.sensor_b}) {
      EXPECT_FALSE(used[s]) << "sensor " << s << " twice";
      used[s] = true;
    }
    const double error =
        1 / SineOfAngle(positions[t.sensor_a], targets[t.target], positions[t.sensor_b]);
    EXPECT_LE(error, kSqrt2 * (1 + kSlack)) << "target " << t.target;
  }
}

TEST(CircleAssignerTest, OtherCountsKeepTheBound) {
  struct Case {
    int groups;
    int targets;
  };
  // Fewer targets than 2n (3 on 8 sensors, 1 on 4), and more (6 on 8: the
  // first 4 by index are tracked).
  for (const Case& c : {Case{2, 3}, Case{1, 1}, Case{2, 6}}) {
    for (std::uint64_t seed = 60; seed < 66; ++seed) {
      const GeometricInstance instance = RandomCircleInstance(c.groups, c.targets, seed);
      const AssignmentResult result = testing::SolveInstance(CircleAssigner(), instance);
      ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
      const int tracked = std::min(c.targets, 2 * c.groups);
      ASSERT_EQ(result.num_tracks, tracked);
      EXPECT_LE(result.max_error, kSqrt2 * (1 + kSlack));
      const AssignmentResult exact = testing::ExactOptimum(instance.candidates);
      EXPECT_LE(result.total_error, kSqrt2 * exact.total_error * (1 + 1e-9));
      std::vector<int> untracked;
      for (int t = tracked; t < c.targets; ++t) untracked.push_back(t);
      EXPECT_EQ(result.untracked_targets, untracked);
    }
  }
}

// ---------------------------------------------------------------- The warm start

// Eight sensors on the circle of radius 10, sensor s at angle 2 pi s / 8:
// group 0 is sensors 0, 2, 4, 6 (pairs (0, 2), (2, 4), (4, 6), (6, 0)),
// group 1 sensors 1, 3, 5, 7. Near the centre every quarter-turn pair is
// seen at about 90 degrees: nobody is defective.
const std::vector<Vec2> kNearCentre = {{0.5, 0.3}, {-0.4, 0.6}, {0.2, -0.5}, {-0.3, -0.2}};

// The tracks of `assigner` on `instance` warm-started at `warm` (sensor a,
// sensor b, target), as (a, b, target) with a < b, by target.
std::vector<SensorTriple> Solved(const GeometricInstance& instance,
                                 std::span<const SensorTriple> warm, AssignmentResult* result) {
  AssignmentProblem problem = instance.Problem();
  for (const SensorTriple& triple : warm) {
    problem.initial.push_back(
        instance.candidates.Find(triple.sensor_a, triple.sensor_b, triple.target));
  }
  *result = CircleAssigner().Solve(problem);
  std::vector<SensorTriple> triples;
  for (const testing::Track& track : testing::TracksOf(instance.candidates, *result)) {
    triples.push_back({track.sensor_a, track.sensor_b, track.target});
  }
  return triples;
}

TEST(CircleAssignerTest, AWarmStartKeepsGroupsAndArrangementsUntilATargetIsDefective) {
  // Not the cold arrangement (targets 0, 1 on (0, 2), (4, 6) and 2, 3 on
  // (1, 3), (5, 7)), yet good for everyone: kept as it is.
  const std::vector<SensorTriple> warm = {{4, 6, 0}, {0, 2, 1}, {3, 5, 2}, {1, 7, 3}};
  AssignmentResult result;
  const GeometricInstance centre = SensorsOnCircle(8, kNearCentre, 10.0);
  EXPECT_EQ(Solved(centre, warm, &result), warm);
  EXPECT_EQ(result.stats.reassignments, 0);
  const std::vector<SensorTriple> cold = {{0, 2, 0}, {4, 6, 1}, {1, 3, 2}, {5, 7, 3}};
  EXPECT_EQ(Solved(centre, {}, &result), cold);

  // Target 0 moves to (-5.5, -5.5), in the lens of its pair (4, 6): it sees
  // (-10, 0) and (0, -10) at 169 degrees. Arrangement 1 fails, so its group
  // swaps targets (arrangement 2): target 0 takes (0, 2), seen at 51
  // degrees, and target 1 (4, 6). Group 1 stays as it was.
  std::vector<Vec2> moved = kNearCentre;
  moved[0] = Vec2(-5.5, -5.5);
  const std::vector<SensorTriple> swapped = {{0, 2, 0}, {4, 6, 1}, {3, 5, 2}, {1, 7, 3}};
  EXPECT_EQ(Solved(SensorsOnCircle(8, moved, 10.0), warm, &result), swapped);
  EXPECT_EQ(result.stats.reassignments, 2);
  EXPECT_LE(result.max_error, kSqrt2 * (1 + kSlack));
}

TEST(CircleAssignerTest, TargetsTheWarmStartLeavesOutTakeTheFreePlacesInIndexOrder) {
  // Target 1 on (2, 4), pair 1 of group 0; target 0 on the diameter (1, 5),
  // which is no quarter-turn pair, so it is placed anew: opposite target 1,
  // on (6, 0), and first of the group (the lower index). Target 2 takes the
  // empty group 1's pair (1, 3).
  const std::vector<Vec2> three(kNearCentre.begin(), kNearCentre.begin() + 3);
  AssignmentResult result;
  const std::vector<SensorTriple> warm = {{2, 4, 1}, {1, 5, 0}};
  const std::vector<SensorTriple> expected = {{0, 6, 0}, {2, 4, 1}, {1, 3, 2}};
  EXPECT_EQ(Solved(SensorsOnCircle(8, three, 10.0), warm, &result), expected);
  // On positions, a triple of an unknown sensor or target is left out too.
  // (The triples list a group's first target first, each pair from the
  // group's rotation: (6, 0).)
  std::string why;
  const std::vector<SensorTriple> unknown = {{99, 2, 0}, {0, 2, 7}, {2, 4, 1}};
  const std::optional<std::vector<SensorTriple>> triples =
      AssignOnCircle(PositionsOf(SensorsOnCircle(8, three, 10.0).scene), three, &why, unknown);
  ASSERT_TRUE(triples.has_value()) << why;
  EXPECT_EQ(*triples, (std::vector<SensorTriple>{{6, 0, 0}, {2, 4, 1}, {1, 3, 2}}));
}

TEST(CircleAssignerTest, PassesTheConformanceKit) {
  const CircleAssigner assigner;
  for (std::uint64_t seed = 600; seed < 610; ++seed) {
    const int groups = 1 + static_cast<int>(seed % 2);
    const GeometricInstance instance =
        RandomCircleInstance(groups, 1 + static_cast<int>(seed % (2 * groups)), seed);
    testing::ExpectConformanceForBothObjectives(assigner, instance);
  }
  const AssignerTraits traits = assigner.traits();
  EXPECT_EQ(traits.min_error_ratio, 1.42);
  EXPECT_GE(*traits.min_error_ratio, kSqrt2);
  EXPECT_TRUE(traits.needs_scene);
  EXPECT_FALSE(traits.supports_max_tracks);
}

}  // namespace
}  // namespace foa::plugins
