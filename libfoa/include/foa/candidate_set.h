// CandidateSet: the valid tracks of one time step, as a flat array plus
// compressed indices from each sensor and each target to the candidates that
// use it (STYLE.md §4). Never a dense sensors^2 x targets table.
//
// Built once per step (by ValidTrackBuilder, or from an explicit instance),
// then read by the assigners. Candidate ids are positions in tracks().
//
//   std::vector<foa::CandidateTrack> tracks = {{0, 1, 0, 0.5}, {1, 2, 0, 0.7}};
//   foa::CandidateSet candidates(/*num_sensors=*/3, /*num_targets=*/1, std::move(tracks));
//   for (int id : candidates.of_sensor(1)) { ... }   // both candidates
//
// Warnings:
//  1. The constructor checks (FOA_CHECK) that every track is well formed:
//     0 <= a < b < num_sensors, 0 <= target < num_targets,
//     0 <= error <= kMaxTrackError, no (a, b, target) twice. An error of -0.0
//     is stored as +0.0, so error bits order like error values. Input readers validate first and
//     report InputErrors; these checks catch programming errors.
//  2. Memory: 24 bytes per candidate plus 12 bytes of indices, plus 8 bytes
//     per sensor and per target.
//  3. Construction is linear: O(candidates + sensors + targets), repeats
//     included (FindRepeatedCandidate).
//  4. Rebuild() makes a set anew in the storage of an old one, from runs
//     (each target's tracks in ascending (a, b) order, as ValidTrackBuilder
//     makes them): the order rules repeats out and gives the target index,
//     so it is one pass fewer and has no repeat search; and a caller that
//     keeps one set over a loop's steps (AttentionPlanner) takes no new
//     memory once the candidates stop growing.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "foa/candidate_track.h"

namespace foa {

// A candidate that repeats an earlier one's (a, b, target): ids `earlier` <
// `later`.
struct RepeatedCandidate {
  int earlier = -1;
  int later = -1;
};

class CandidateSet {
 public:
  CandidateSet() = default;
  CandidateSet(int num_sensors, int num_targets, std::vector<CandidateTrack> tracks);
  // As above, for a reader of input that reports a repeated (a, b, target)
  // itself: *repeat receives FindRepeatedCandidate's answer instead of the
  // check failing (the set is then built, repeat included). One pass over
  // the candidates instead of FindRepeatedCandidate's before construction.
  CandidateSet(int num_sensors, int num_targets, std::vector<CandidateTrack> tracks,
               std::optional<RepeatedCandidate>* repeat);

  // Makes this set anew, in place, from each target's tracks: runs[k] holds
  // target k's, in strictly ascending (a, b) order, so that the tracks come
  // out ordered by target and then (a, b), and the order alone proves that
  // no (a, b, target) repeats. num_targets() becomes runs.size(). Checks as
  // the constructor does (warning 1), and the order (FOA_CHECK).
  void Rebuild(int num_sensors, std::span<const std::span<const CandidateTrack>> runs);

  int num_sensors() const { return num_sensors_; }
  int num_targets() const { return num_targets_; }
  int size() const { return static_cast<int>(tracks_.size()); }
  bool empty() const { return tracks_.empty(); }

  std::span<const CandidateTrack> tracks() const { return tracks_; }
  const CandidateTrack& operator[](int id) const { return tracks_[id]; }

  // Ids of the candidates that use `sensor` (as a or b), ascending.
  std::span<const std::int32_t> of_sensor(int sensor) const;
  // Ids of the candidates that track `target`, ascending.
  std::span<const std::int32_t> of_target(int target) const;

  // The id of the candidate (a, b, target), with a and b in either order,
  // or -1. O(candidates of the target).
  int Find(int sensor_a, int sensor_b, int target) const;

 private:
  // FOA_CHECKs one track against the counts, making an error of -0.0 +0.0.
  void CheckTrack(CandidateTrack& track) const;
  // sensor_begin_ and sensor_ids_ from tracks_.
  void BuildSensorIndex();

  int num_sensors_ = 0;
  int num_targets_ = 0;
  std::vector<CandidateTrack> tracks_;
  // CSR indices: the candidates of sensor s are sensor_ids_[sensor_begin_[s]
  // .. sensor_begin_[s + 1]), likewise for targets.
  std::vector<std::int64_t> sensor_begin_;
  std::vector<std::int32_t> sensor_ids_;
  std::vector<std::int64_t> target_begin_;
  std::vector<std::int32_t> target_ids_;
};

// Of the repeated (a, b, target) in `tracks`, the one with the lowest
// `later` id (and the copy it repeats), or nullopt when all are distinct.
// The tracks' indices must be in range, with a < b. Linear: the ids are
// bucketed by target, then by sensor a within each target, never sorted.
std::optional<RepeatedCandidate> FindRepeatedCandidate(int num_sensors, int num_targets,
                                                       std::span<const CandidateTrack> tracks);

}  // namespace foa
