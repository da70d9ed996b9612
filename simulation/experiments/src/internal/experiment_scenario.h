// What the two experiment scenario readers share: the keys every scenario
// has, the optional list of starts, and the random starts drawn from the
// seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/simulation/region.h"
#include "foa/simulation/trajectory.h"
#include "internal/yaml_reader.h"

namespace foa::simulation::internal {

// The pseudo-sensor streams of an experiment's CommonRandomNumbers, apart
// from the truth's (-1) and from every real sensor's (>= 0), so one seed
// serves all: a sensor's measurement noise is keyed (step, sensor, target).
inline constexpr int kStartStream = -2;            // random starts and headings
inline constexpr int kOdometryStream = -3;         // circle: odometry noise
inline constexpr int kInitialEstimateStream = -4;  // circle: the filters' starts

// `steps` in [1, kMaxExperimentSteps].
int ReadSteps(const YamlReader& node);
// A list of `count` points inside `region`, or the error at the list (wrong
// length) or at the point (outside).
std::vector<Vec2> ReadStarts(const YamlReader& node, int count, const Region& region);

// `count` positions uniform in `region` (Region::UniformPoint), drawn from
// `seed` on kStartStream; or `explicit_starts` when given. Velocities:
// `speed` m/s along a uniform heading.
std::vector<TargetStart> MakeStarts(const std::vector<Vec2>& explicit_starts, int count,
                                    const Region& region, double speed, std::uint64_t seed);

}  // namespace foa::simulation::internal
