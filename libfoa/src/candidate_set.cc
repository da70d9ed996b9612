#include "foa/candidate_set.h"

#include <algorithm>
#include <array>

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

}  // namespace

CandidateSet::CandidateSet(int num_sensors, int num_targets, std::vector<CandidateTrack> tracks)
    : num_sensors_(num_sensors), num_targets_(num_targets), tracks_(std::move(tracks)) {
  FOA_CHECK(num_sensors >= 0 && num_targets >= 0) << "negative counts";
  FOA_CHECK(tracks_.size() < static_cast<std::size_t>(INT32_MAX)) << "too many candidates";
  for (CandidateTrack& track : tracks_) {
    track.error += 0.0;  // -0.0 becomes +0.0
    FOA_CHECK(0 <= track.sensor_a && track.sensor_a < track.sensor_b &&
              track.sensor_b < num_sensors)
        << "sensors (" << track.sensor_a << ", " << track.sensor_b << ") of " << num_sensors;
    FOA_CHECK(0 <= track.target && track.target < num_targets)
        << "target " << track.target << " of " << num_targets;
    FOA_CHECK(track.error >= 0 && track.error <= kMaxTrackError) << "error " << track.error;
  }
  const int n = size();
  BuildIndex(
      num_sensors, n,
      [this](int id) { return std::array<int, 2>{tracks_[id].sensor_a, tracks_[id].sensor_b}; },
      &sensor_begin_, &sensor_ids_);
  BuildIndex(
      num_targets, n, [this](int id) { return std::array<int, 1>{tracks_[id].target}; },
      &target_begin_, &target_ids_);

  std::vector<std::pair<int, int>> pairs;
  for (int target = 0; target < num_targets; ++target) {
    pairs.clear();
    for (int id : of_target(target)) pairs.emplace_back(tracks_[id].sensor_a, tracks_[id].sensor_b);
    std::sort(pairs.begin(), pairs.end());
    FOA_CHECK(std::adjacent_find(pairs.begin(), pairs.end()) == pairs.end())
        << "a sensor pair is listed twice for target " << target;
  }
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
