// Seeded random candidate sets for tests and benchmarks.
//
// Reproducible across compilers and standard libraries: the generator is
// std::mt19937_64 (fully specified by the standard) and the uniform draws
// are computed here, not by the implementation-defined distributions.
//
//   foa::CandidateSet small = foa::testing::RandomCandidates(8, 4, 0.3, /*seed=*/7);
//   foa::CandidateSet big = foa::testing::NearestSensorCandidates(5000, 20, /*seed=*/1);
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "foa/candidate_set.h"
#include "foa/geometry.h"

namespace foa::testing {

// Uniform in [0, 1), 53 random bits.
inline double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

// A standard normal draw (Box-Muller) from the same reproducible uniforms.
inline double StandardNormal(std::mt19937_64& rng) {
  const double u1 = 1.0 - Uniform01(rng);  // in (0, 1]: log(u1) is finite
  const double u2 = Uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

// Every (pair, target) is a candidate with probability `density`, with an
// error uniform in [0, 1).
inline CandidateSet RandomCandidates(int num_sensors, int num_targets, double density,
                                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<CandidateTrack> tracks;
  for (int target = 0; target < num_targets; ++target) {
    for (int a = 0; a < num_sensors; ++a) {
      for (int b = a + 1; b < num_sensors; ++b) {
        if (Uniform01(rng) < density) tracks.push_back({a, b, target, Uniform01(rng)});
      }
    }
  }
  return CandidateSet(num_sensors, num_targets, std::move(tracks));
}

// The benchmark family of the foundation issue: 2n sensors and n targets
// uniform in the unit square; each target's candidates are all pairs of its
// `nearest` nearest sensors, so N = n * nearest * (nearest - 1) / 2. The
// error of a pair is r_a r_b / |sin angle a-k-b| (bearing-gdop with unit
// noise), so nearby, well-spread pairs rate best.
inline CandidateSet NearestSensorCandidates(int num_targets, int nearest, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int num_sensors = 2 * num_targets;
  std::vector<Vec2> sensors(num_sensors);
  std::vector<Vec2> targets(num_targets);
  for (Vec2& p : sensors) p = {Uniform01(rng), Uniform01(rng)};
  for (Vec2& p : targets) p = {Uniform01(rng), Uniform01(rng)};

  // Sensors bucketed in a grid of about two per cell; each target searches
  // rings of cells outward until the ring cannot hold anything nearer.
  const int cells = std::max(1, static_cast<int>(std::sqrt(num_sensors / 2.0)));
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(cells) * cells);
  auto cell_of = [cells](double x) { return std::min(cells - 1, static_cast<int>(x * cells)); };
  for (int s = 0; s < num_sensors; ++s) {
    grid[cell_of(sensors[s].y()) * cells + cell_of(sensors[s].x())].push_back(s);
  }
  const int k = std::min(nearest, num_sensors);
  std::vector<CandidateTrack> tracks;
  tracks.reserve(static_cast<std::size_t>(num_targets) * k * (k - 1) / 2);
  std::vector<std::pair<double, int>> found;
  for (int t = 0; t < num_targets; ++t) {
    const Vec2& target = targets[t];
    const int cx = cell_of(target.x());
    const int cy = cell_of(target.y());
    found.clear();
    for (int ring = 0;; ++ring) {
      for (int y = cy - ring; y <= cy + ring; ++y) {
        for (int x = cx - ring; x <= cx + ring; ++x) {
          if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring) continue;
          if (x < 0 || y < 0 || x >= cells || y >= cells) continue;
          for (int s : grid[y * cells + x]) found.emplace_back((sensors[s] - target).norm(), s);
        }
      }
      // Everything outside the searched square is at least `ring / cells` away.
      if (static_cast<int>(found.size()) >= k) {
        std::nth_element(found.begin(), found.begin() + (k - 1), found.end());
        if (found[k - 1].first <= static_cast<double>(ring) / cells || ring > cells) break;
      } else if (ring > cells) {
        break;
      }
    }
    std::sort(found.begin(), found.end());
    found.resize(std::min<std::size_t>(found.size(), k));
    std::vector<int> chosen;
    for (const auto& [unused, s] : found) chosen.push_back(s);
    std::sort(chosen.begin(), chosen.end());
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      for (std::size_t j = i + 1; j < chosen.size(); ++j) {
        const Vec2 u = sensors[chosen[i]] - target;
        const Vec2 v = sensors[chosen[j]] - target;
        const double sine = std::abs(Cross(u, v)) / (u.norm() * v.norm());
        if (sine > 0) tracks.push_back({chosen[i], chosen[j], t, u.norm() * v.norm() / sine});
      }
    }
  }
  return CandidateSet(num_sensors, num_targets, std::move(tracks));
}

}  // namespace foa::testing
