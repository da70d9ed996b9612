// RunLineBenchmark: the timing behind `foa bench line --targets N` — the
// core of line-2approx (AssignTable1(), the very function the assigner
// calls) on N targets and 2N cameras, beside the time to std::sort N
// doubles in the same run (benchmark_timing.h).
//
//   foa::bench::BenchmarkTiming timing = foa::bench::RunLineBenchmark(1'000'000, 1);
//
// The instance: 2N camera positions uniform in [0, 1000) m, in random order,
// and N depths uniform in [1, 100) m, from std::mt19937_64(seed). Timed:
// AssignTable1() on those arrays — sorting the cameras along the line, the
// targets by depth and the pairs by baseline, and the Lemma 4 assignment.
// Not timed: fitting the line to a scene and the candidate lookup, which an
// AssignmentProblem needs and 10^6 targets cannot have (a CandidateSet of
// every pair would hold 2 * 10^18 tracks).
//
// Goal (issue 4): seconds <= 0.5 for N = 10^6, and <= 3 sort_seconds.
#pragma once

#include <cstdint>

#include "runs/benchmark_timing.h"

namespace foa::bench {

// N = targets >= 1. The best of kBenchmarkRepetitions runs of each part.
BenchmarkTiming RunLineBenchmark(int targets, std::uint64_t seed);

}  // namespace foa::bench
