// CandidateTrack: the paper's triple (c_i, c_j, t_k) with its error — one
// way of tracking target k with the sensor pair {a, b}.
#pragma once

#include <cstdint>

namespace foa {

// The largest error a candidate may have: larger ones are treated as
// infinite, so that sums over up to 10^7 tracks stay finite.
inline constexpr double kMaxTrackError = 1e300;

struct CandidateTrack {
  std::int32_t sensor_a = 0;  // the pair's lower sensor index
  std::int32_t sensor_b = 0;  // the pair's higher sensor index, > sensor_a
  std::int32_t target = 0;
  double error = 0.0;  // in [+0, kMaxTrackError]

  // Two tracks conflict when they share a sensor or a target: they cannot
  // both be in an assignment.
  bool ConflictsWith(const CandidateTrack& other) const {
    return target == other.target || sensor_a == other.sensor_a || sensor_a == other.sensor_b ||
           sensor_b == other.sensor_a || sensor_b == other.sensor_b;
  }
};

}  // namespace foa
