#include "foa/candidate_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "foa/check.h"
#include "foa/testing/random_instances.h"

namespace foa {
namespace {

TEST(CandidateSetTest, IndexesEveryCandidateUnderItsSensorsAndTarget) {
  // Sensors 0..3, targets 0..1.
  CandidateSet set(4, 2, {{0, 1, 0, 0.5}, {1, 2, 0, 0.25}, {0, 3, 1, 1.0}, {2, 3, 1, 2.0}});
  EXPECT_EQ(set.size(), 4);
  EXPECT_EQ(std::vector<int>(set.of_sensor(0).begin(), set.of_sensor(0).end()),
            (std::vector<int>{0, 2}));
  EXPECT_EQ(std::vector<int>(set.of_sensor(1).begin(), set.of_sensor(1).end()),
            (std::vector<int>{0, 1}));
  EXPECT_EQ(std::vector<int>(set.of_sensor(2).begin(), set.of_sensor(2).end()),
            (std::vector<int>{1, 3}));
  EXPECT_EQ(std::vector<int>(set.of_sensor(3).begin(), set.of_sensor(3).end()),
            (std::vector<int>{2, 3}));
  EXPECT_EQ(std::vector<int>(set.of_target(0).begin(), set.of_target(0).end()),
            (std::vector<int>{0, 1}));
  EXPECT_EQ(std::vector<int>(set.of_target(1).begin(), set.of_target(1).end()),
            (std::vector<int>{2, 3}));
}

TEST(CandidateSetTest, FindsPairsInEitherOrder) {
  CandidateSet set(4, 2, {{0, 1, 0, 0.5}, {1, 2, 0, 0.25}, {0, 3, 1, 1.0}});
  EXPECT_EQ(set.Find(1, 2, 0), 1);
  EXPECT_EQ(set.Find(2, 1, 0), 1);
  EXPECT_EQ(set.Find(3, 0, 1), 2);
  EXPECT_EQ(set.Find(0, 3, 0), -1);  // right pair, wrong target
  EXPECT_EQ(set.Find(0, 1, 5), -1);  // no such target
}

TEST(CandidateSetTest, IndexSizesMatchAFreshCountOnRandomInstances) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CandidateSet set = testing::RandomCandidates(9, 5, 0.3, seed);
    std::vector<int> sensor_count(9, 0), target_count(5, 0);
    for (const CandidateTrack& track : set.tracks()) {
      ++sensor_count[track.sensor_a];
      ++sensor_count[track.sensor_b];
      ++target_count[track.target];
    }
    for (int s = 0; s < 9; ++s) {
      EXPECT_EQ(static_cast<int>(set.of_sensor(s).size()), sensor_count[s]);
      for (int id : set.of_sensor(s)) {
        EXPECT_TRUE(set[id].sensor_a == s || set[id].sensor_b == s);
      }
    }
    for (int t = 0; t < 5; ++t) {
      EXPECT_EQ(static_cast<int>(set.of_target(t).size()), target_count[t]);
      for (int id : set.of_target(t)) EXPECT_EQ(set[id].target, t);
    }
  }
}

TEST(CandidateSetTest, RejectsMalformedTracksAsBrokenInvariants) {
  EXPECT_THROW(CandidateSet(3, 1, {{1, 0, 0, 0.5}}), InvariantError);   // a > b
  EXPECT_THROW(CandidateSet(3, 1, {{1, 1, 0, 0.5}}), InvariantError);   // a == b
  EXPECT_THROW(CandidateSet(3, 1, {{0, 3, 0, 0.5}}), InvariantError);   // b out of range
  EXPECT_THROW(CandidateSet(3, 1, {{0, 1, 1, 0.5}}), InvariantError);   // target out of range
  EXPECT_THROW(CandidateSet(3, 1, {{0, 1, 0, -1.0}}), InvariantError);  // negative error
  EXPECT_THROW(CandidateSet(3, 1, {{0, 1, 0, std::numeric_limits<double>::infinity()}}),
               InvariantError);
  EXPECT_THROW(CandidateSet(3, 1, {{0, 1, 0, 0.5}, {0, 1, 0, 0.7}}), InvariantError);  // twice
}

// Ids 1 and 3 are one (a, b, target), as are 0, 4 and 5; ids 0 and 2 share
// the pair but not the target. The repeat with the lowest later id is 3
// (of 1), before 4 (of 0).
TEST(CandidateSetTest, FindsTheRepeatWithTheLowestLaterId) {
  const std::vector<CandidateTrack> tracks = {{0, 1, 0, 0.5}, {1, 2, 0, 0.5}, {0, 1, 1, 0.5},
                                              {1, 2, 0, 0.7}, {0, 1, 0, 0.5}, {0, 1, 0, 0.1}};
  const std::optional<RepeatedCandidate> repeat = FindRepeatedCandidate(3, 2, tracks);
  ASSERT_TRUE(repeat.has_value());
  EXPECT_EQ(repeat->earlier, 1);
  EXPECT_EQ(repeat->later, 3);
  // Three copies (ids 1, 2 and 4): the second repeats the first.
  const std::vector<CandidateTrack> triple = {
      {2, 3, 1, 0.0}, {0, 3, 1, 0.0}, {0, 3, 1, 0.0}, {0, 1, 0, 0.0}, {0, 3, 1, 0.0}};
  const std::optional<RepeatedCandidate> first = FindRepeatedCandidate(4, 2, triple);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->earlier, 1);
  EXPECT_EQ(first->later, 2);
  EXPECT_FALSE(FindRepeatedCandidate(3, 2, std::span(tracks).first(3)).has_value());
  EXPECT_FALSE(FindRepeatedCandidate(0, 0, {}).has_value());
}

// Against a brute force over all pairs of ids, on random tracks with many
// repeats (few sensors and targets) in any order.
TEST(CandidateSetTest, FindsRepeatsAsABruteForceDoes) {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 300; ++round) {
    const int num_sensors = 2 + static_cast<int>(rng() % 5);
    const int num_targets = 1 + static_cast<int>(rng() % 3);
    std::vector<CandidateTrack> tracks(rng() % 12);
    for (CandidateTrack& track : tracks) {
      const int a = static_cast<int>(rng() % (num_sensors - 1));
      const int b = a + 1 + static_cast<int>(rng() % (num_sensors - 1 - a));
      track = {a, b, static_cast<int>(rng() % num_targets), 0.0};
    }
    std::optional<RepeatedCandidate> expected;
    for (int later = 0; later < static_cast<int>(tracks.size()) && !expected; ++later) {
      for (int earlier = 0; earlier < later; ++earlier) {
        const CandidateTrack& x = tracks[earlier];
        const CandidateTrack& y = tracks[later];
        if (x.sensor_a == y.sensor_a && x.sensor_b == y.sensor_b && x.target == y.target) {
          expected = RepeatedCandidate{earlier, later};
          break;
        }
      }
    }
    // Declaring 10^6 more sensors than the tracks use takes the sorting
    // path, which must agree too.
    for (const int declared_sensors : {num_sensors, num_sensors + 1'000'000}) {
      const std::optional<RepeatedCandidate> found =
          FindRepeatedCandidate(declared_sensors, num_targets, tracks);
      ASSERT_EQ(found.has_value(), expected.has_value()) << "round " << round;
      if (expected) {
        EXPECT_EQ(found->earlier, expected->earlier) << "round " << round;
        EXPECT_EQ(found->later, expected->later) << "round " << round;
      }
    }
  }
}

TEST(CandidateSetTest, StoresANegativeZeroErrorAsPositiveZero) {
  // -0.0 >= 0 is a valid error; stored as +0.0 its bits order like values.
  CandidateSet set(2, 1, {{0, 1, 0, -0.0}});
  EXPECT_FALSE(std::signbit(set[0].error));
}

TEST(CandidateSetTest, AcceptsErrorsUpToTheLimitOnly) {
  EXPECT_NO_THROW(CandidateSet(2, 1, {{0, 1, 0, kMaxTrackError}}));
  EXPECT_THROW(CandidateSet(2, 1, {{0, 1, 0, 2 * kMaxTrackError}}), InvariantError);
}

TEST(CandidateTrackTest, ConflictsWhenSharingASensorOrTheTarget) {
  const CandidateTrack track{1, 2, 0, 0.0};
  EXPECT_TRUE(track.ConflictsWith({0, 1, 1, 0.0}));  // shares sensor 1
  EXPECT_TRUE(track.ConflictsWith({2, 3, 1, 0.0}));  // shares sensor 2
  EXPECT_TRUE(track.ConflictsWith({3, 4, 0, 0.0}));  // shares the target
  EXPECT_FALSE(track.ConflictsWith({0, 3, 1, 0.0}));
}

}  // namespace
}  // namespace foa
