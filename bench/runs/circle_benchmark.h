// RunCircleBenchmark: the timing behind `foa bench circle --targets N` —
// the core of circle-1.42 (AssignOnCircle(), the very function the assigner
// calls) on N targets and 2N range sensors, beside the time to std::sort N
// doubles in the same run (benchmark_timing.h).
//
//   foa::bench::BenchmarkTiming timing = foa::bench::RunCircleBenchmark(1'000'000, 1);
//
// The instance: 4n = 2N sensors (n = ceil(N / 2)) equally spaced on a circle
// of radius 1000 m about (3, -2), from a random starting angle and listed in
// random order, and N targets uniform in the disc, from
// std::mt19937_64(seed). Timed: AssignOnCircle() — the circle fit and its
// checks (one atan2 per sensor), the inside test, the per-group swaps. Not
// timed: the candidate lookup, which 10^6 targets cannot have.
//
// Goal (issue 4): seconds <= 0.3 for N = 10^6, and <= 3 sort_seconds.
#pragma once

#include <cstdint>

#include "runs/benchmark_timing.h"

namespace foa::bench {

// N = targets >= 1. The best of kBenchmarkRepetitions runs of each part.
BenchmarkTiming RunCircleBenchmark(int targets, std::uint64_t seed);

}  // namespace foa::bench
