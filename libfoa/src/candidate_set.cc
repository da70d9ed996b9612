#include "foa/candidate_set.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <tuple>
#include <utility>

#include "foa/check.h"

namespace foa {
namespace {

// Counting sort of candidate ids into per-key buckets: begin has keys + 1
// offsets, ids lists every id under each of its keys in ascending order.
template <typename KeysOf>
void BuildIndex(int num_keys, int num_tracks, KeysOf keys_of, std::vector<std::int64_t>* begin,
                std::vector<std::int32_t>* ids) {
  begin->assign(static_cast<std::size_t>(num_keys) + 1, 0);
  for (int id = 0; id < num_tracks; ++id) {
    for (int key : keys_of(id)) ++(*begin)[key + 1];
  }
  for (int key = 0; key < num_keys; ++key) (*begin)[key + 1] += (*begin)[key];
  ids->resize(static_cast<std::size_t>(begin->back()));
  std::vector<std::int64_t> next(begin->begin(), begin->end() - 1);
  for (int id = 0; id < num_tracks; ++id) {
    for (int key : keys_of(id)) (*ids)[next[key]++] = id;
  }
}

// The ids of each target, ascending: target_ids[target_begin[k] ..
// target_begin[k + 1]).
void BuildTargetIndex(int num_targets, std::span<const CandidateTrack> tracks,
                      std::vector<std::int64_t>* target_begin,
                      std::vector<std::int32_t>* target_ids) {
  BuildIndex(
      num_targets, static_cast<int>(tracks.size()),
      [tracks](int id) { return std::array<int, 1>{tracks[id].target}; }, target_begin, target_ids);
}

// FindRepeatedCandidate over a target index. Within one target, the ids of
// each sensor a are chained into a list (head[a], then next[id]); each list
// is walked once, remembering for every sensor b the lowest id seen with it.
// A b seen twice in one list is a repeat, and the larger of its two ids is a
// candidate for `later`; the lowest of those over all lists has exactly one
// earlier copy, the lowest id of its (a, b, target). O(candidates + sensors):
// the per-sensor arrays are never cleared, only stamped with the list's owner.
std::optional<RepeatedCandidate> FindRepeat(int num_sensors, std::span<const CandidateTrack> tracks,
                                            std::span<const std::int64_t> target_begin,
                                            std::span<const std::int32_t> target_ids) {
  const auto sensors = static_cast<std::size_t>(num_sensors);
  std::vector<std::int32_t> head(sensors, -1);
  std::vector<std::int32_t> next(tracks.size(), -1);
  std::vector<std::int32_t> b_list(sensors, -1);  // the list that last saw b
  std::vector<std::int32_t> b_lowest(sensors, 0);
  std::optional<RepeatedCandidate> found;
  for (std::size_t k = 0; k + 1 < target_begin.size(); ++k) {
    const auto ids = target_ids.subspan(target_begin[k], target_begin[k + 1] - target_begin[k]);
    for (std::int32_t id : ids) {
      next[id] = head[tracks[id].sensor_a];
      head[tracks[id].sensor_a] = id;
    }
    for (std::int32_t id : ids) {
      const std::int32_t list = head[tracks[id].sensor_a];
      if (list < 0) continue;  // walked already
      head[tracks[id].sensor_a] = -1;
      for (std::int32_t j = list; j >= 0; j = next[j]) {
        const int b = tracks[j].sensor_b;
        if (b_list[b] != list) {
          b_list[b] = list;
          b_lowest[b] = j;
          continue;
        }
        const std::int32_t later = std::max(j, b_lowest[b]);
        if (!found || later < found->later)
          found = RepeatedCandidate{std::min(j, b_lowest[b]), later};
        b_lowest[b] = std::min(j, b_lowest[b]);
      }
    }
  }
  return found;
}

// The same answer by sorting the ids by (target, a, b, id): the first two
// ids of a run of equal triples are a repeat, and the run whose second id is
// lowest gives the answer. O(n log n) time but O(n) memory, for a few tracks
// over many declared sensors or targets, where the buckets above would take
// memory of the declared counts (an explicit file may declare 10^7 of each).
std::optional<RepeatedCandidate> FindRepeatBySorting(std::span<const CandidateTrack> tracks) {
  auto triple = [tracks](std::int32_t id) {
    return std::tuple(tracks[id].target, tracks[id].sensor_a, tracks[id].sensor_b);
  };
  std::vector<std::int32_t> ids(tracks.size());
  std::iota(ids.begin(), ids.end(), 0);
  std::sort(ids.begin(), ids.end(), [&triple](std::int32_t x, std::int32_t y) {
    return std::pair(triple(x), x) < std::pair(triple(y), y);
  });
  std::optional<RepeatedCandidate> found;
  for (std::size_t i = 1; i < ids.size(); ++i) {
    const bool second_of_its_run =
        triple(ids[i]) == triple(ids[i - 1]) && (i < 2 || triple(ids[i - 2]) != triple(ids[i]));
    if (second_of_its_run && (!found || ids[i] < found->later)) {
      found = RepeatedCandidate{ids[i - 1], ids[i]};
    }
  }
  return found;
}

}  // namespace

std::optional<RepeatedCandidate> FindRepeatedCandidate(int num_sensors, int num_targets,
                                                       std::span<const CandidateTrack> tracks) {
  const std::size_t declared = static_cast<std::size_t>(num_sensors) + num_targets;
  if (declared > 4 * tracks.size() + 4096) return FindRepeatBySorting(tracks);
  std::vector<std::int64_t> target_begin;
  std::vector<std::int32_t> target_ids;
  BuildTargetIndex(num_targets, tracks, &target_begin, &target_ids);
  return FindRepeat(num_sensors, tracks, target_begin, target_ids);
}

CandidateSet::CandidateSet(int num_sensors, int num_targets, std::vector<CandidateTrack> tracks)
    : CandidateSet(num_sensors, num_targets, std::move(tracks), nullptr) {}

CandidateSet::CandidateSet(int num_sensors, int num_targets, std::vector<CandidateTrack> tracks,
                           std::optional<RepeatedCandidate>* repeat)
    : num_sensors_(num_sensors), num_targets_(num_targets), tracks_(std::move(tracks)) {
  FOA_CHECK(num_sensors >= 0 && num_targets >= 0) << "negative counts";
  FOA_CHECK(tracks_.size() < static_cast<std::size_t>(INT32_MAX)) << "too many candidates";
  for (CandidateTrack& track : tracks_) CheckTrack(track);
  BuildSensorIndex();
  BuildTargetIndex(num_targets, tracks_, &target_begin_, &target_ids_);
  std::optional<RepeatedCandidate> found =
      FindRepeat(num_sensors, tracks_, target_begin_, target_ids_);
  if (repeat != nullptr) {
    *repeat = found;
    return;
  }
  FOA_CHECK(!found) << "a sensor pair is listed twice for target " << tracks_[found->later].target;
}

void CandidateSet::Rebuild(int num_sensors, std::span<const std::span<const CandidateTrack>> runs) {
  FOA_CHECK(num_sensors >= 0) << "negative counts";
  num_sensors_ = num_sensors;
  num_targets_ = static_cast<int>(runs.size());
  std::size_t total = 0;
  for (std::span<const CandidateTrack> run : runs) total += run.size();
  FOA_CHECK(total < static_cast<std::size_t>(INT32_MAX)) << "too many candidates";
  tracks_.clear();  // keeps its storage
  tracks_.reserve(total);
  target_begin_.resize(runs.size() + 1);
  target_begin_[0] = 0;
  for (int k = 0; k < num_targets_; ++k) {
    const CandidateTrack* previous = nullptr;
    for (const CandidateTrack& track : runs[k]) {
      CheckTrack(tracks_.emplace_back(track));
      FOA_CHECK(track.target == k) << "target " << track.target << " in the run of target " << k;
      FOA_CHECK(previous == nullptr || std::pair(previous->sensor_a, previous->sensor_b) <
                                           std::pair(track.sensor_a, track.sensor_b))
          << "target " << k << "'s sensors (" << track.sensor_a << ", " << track.sensor_b
          << ") out of ascending order";
      previous = &track;
    }
    target_begin_[k + 1] = static_cast<std::int64_t>(tracks_.size());
  }
  target_ids_.resize(total);
  std::iota(target_ids_.begin(), target_ids_.end(), 0);
  BuildSensorIndex();
}

void CandidateSet::CheckTrack(CandidateTrack& track) const {
  track.error += 0.0;  // -0.0 becomes +0.0
  FOA_CHECK(0 <= track.sensor_a && track.sensor_a < track.sensor_b && track.sensor_b < num_sensors_)
      << "sensors (" << track.sensor_a << ", " << track.sensor_b << ") of " << num_sensors_;
  FOA_CHECK(0 <= track.target && track.target < num_targets_)
      << "target " << track.target << " of " << num_targets_;
  FOA_CHECK(track.error >= 0 && track.error <= kMaxTrackError) << "error " << track.error;
}

void CandidateSet::BuildSensorIndex() {
  BuildIndex(
      num_sensors_, size(),
      [this](int id) {
        return std::array<int, 2>{tracks_[id].sensor_a, tracks_[id].sensor_b};
      },
      &sensor_begin_, &sensor_ids_);
}

std::span<const std::int32_t> CandidateSet::of_sensor(int sensor) const {
  return {sensor_ids_.data() + sensor_begin_[sensor],
          static_cast<std::size_t>(sensor_begin_[sensor + 1] - sensor_begin_[sensor])};
}

std::span<const std::int32_t> CandidateSet::of_target(int target) const {
  return {target_ids_.data() + target_begin_[target],
          static_cast<std::size_t>(target_begin_[target + 1] - target_begin_[target])};
}

int CandidateSet::Find(int sensor_a, int sensor_b, int target) const {
  if (target < 0 || target >= num_targets_) return -1;
  const int low = std::min(sensor_a, sensor_b);
  const int high = std::max(sensor_a, sensor_b);
  for (int id : of_target(target)) {
    if (tracks_[id].sensor_a == low && tracks_[id].sensor_b == high) return id;
  }
  return -1;
}

}  // namespace foa
