#include "foa/candidate_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <tuple>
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

// Target k's tracks of `tracks`, sorted by (target, a, b): Rebuild's runs.
std::vector<std::span<const CandidateTrack>> RunsOf(std::span<const CandidateTrack> tracks,
                                                    int num_targets) {
  std::vector<std::span<const CandidateTrack>> runs(num_targets);
  for (std::size_t i = 0, j = 0; i < tracks.size(); i = j) {
    while (j < tracks.size() && tracks[j].target == tracks[i].target) ++j;
    runs[tracks[i].target] = tracks.subspan(i, j - i);
  }
  return runs;
}

// One set rebuilt over random instances, larger ones first: each time the
// constructor's set of the same sorted tracks, in the storage of the
// largest before it.
TEST(CandidateSetTest, RebuildGivesTheConstructorsSetInTheOldStorage) {
  CandidateSet rebuilt;
  const CandidateTrack* storage = nullptr;  // of the largest set so far
  int largest = 0;
  int reused = 0;
  for (int size : {40, 25, 12, 3, 0}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      std::vector<CandidateTrack> tracks;
      const CandidateSet random = testing::RandomCandidates(size, size / 2 + 1, 0.4, seed);
      tracks.assign(random.tracks().begin(), random.tracks().end());
      std::sort(tracks.begin(), tracks.end(), [](const CandidateTrack& x, const CandidateTrack& y) {
        return std::tuple(x.target, x.sensor_a, x.sensor_b) <
               std::tuple(y.target, y.sensor_a, y.sensor_b);
      });
      const CandidateSet expected(size, size / 2 + 1, tracks);
      rebuilt.Rebuild(size, RunsOf(tracks, size / 2 + 1));
      ASSERT_EQ(rebuilt.size(), expected.size());
      ASSERT_EQ(rebuilt.num_sensors(), size);
      ASSERT_EQ(rebuilt.num_targets(), size / 2 + 1);
      for (int id = 0; id < expected.size(); ++id) {
        EXPECT_EQ(rebuilt[id].sensor_a, expected[id].sensor_a);
        EXPECT_EQ(rebuilt[id].sensor_b, expected[id].sensor_b);
        EXPECT_EQ(rebuilt[id].target, expected[id].target);
        EXPECT_EQ(rebuilt[id].error, expected[id].error);
      }
      auto same = [](std::span<const std::int32_t> x, std::span<const std::int32_t> y) {
        return std::equal(x.begin(), x.end(), y.begin(), y.end());
      };
      for (int s = 0; s < size; ++s) EXPECT_TRUE(same(rebuilt.of_sensor(s), expected.of_sensor(s)));
      for (int k = 0; k <= size / 2; ++k) {
        EXPECT_TRUE(same(rebuilt.of_target(k), expected.of_target(k)));
      }
      if (rebuilt.size() > largest) {
        largest = rebuilt.size();
        storage = rebuilt.tracks().data();
      } else if (!rebuilt.empty()) {
        EXPECT_EQ(rebuilt.tracks().data(), storage) << size << " " << seed;
        ++reused;
      }
    }
  }
  EXPECT_GT(reused, 10);
}

// The order of a run is what proves that nothing repeats, so a run out of
// order, a repeat and a track in another target's run are broken invariants.
TEST(CandidateSetTest, RebuildRejectsRunsOutOfOrderRepeatedOrOfAnotherTarget) {
  CandidateSet set;
  const std::vector<CandidateTrack> descending = {{1, 2, 0, 0.5}, {0, 3, 0, 0.5}};
  const std::vector<CandidateTrack> repeated = {{0, 1, 0, 0.5}, {0, 1, 0, 0.7}};
  const std::vector<CandidateTrack> other = {{0, 1, 1, 0.5}};
  const std::vector<CandidateTrack> fine = {{0, 1, 0, 0.5}, {0, 3, 0, 0.5}, {1, 2, 0, 0.5}};
  using Runs = std::vector<std::span<const CandidateTrack>>;
  EXPECT_THROW(set.Rebuild(4, Runs{descending}), InvariantError);
  EXPECT_THROW(set.Rebuild(4, Runs{repeated}), InvariantError);
  EXPECT_THROW(set.Rebuild(4, Runs{other, {}}), InvariantError);
  EXPECT_THROW(set.Rebuild(2, Runs{fine}), InvariantError);  // sensor 3 of 2
  set.Rebuild(4, Runs{fine});
  EXPECT_EQ(set.size(), 3);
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
