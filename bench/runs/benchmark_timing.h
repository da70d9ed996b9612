// BenchmarkTiming: what a geometric assigner's benchmark routine reports —
// the time of the algorithm and, measured in the same run, the time to sort
// as many doubles as there are targets, so figures from different machines
// compare as multiples of a sort.
//
//   foa::bench::BenchmarkTiming timing = foa::bench::RunLineBenchmark(1'000'000, 1);
//   std::printf("{\"targets\": %d, \"seconds\": %g, \"sort_seconds\": %g}\n",
//               timing.targets, timing.seconds, timing.sort_seconds);
//
// Warnings:
//  1. Wall-clock times on whatever else the machine is running: each routine
//     reports the best of a few repetitions to damp that noise.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace foa::bench {

struct BenchmarkTiming {
  int targets = 0;
  double seconds = 0.0;       // the algorithm, best of the repetitions
  double sort_seconds = 0.0;  // std::sort of `targets` uniform doubles, best of as many
};

// Repetitions of each timed piece; the best is reported.
inline constexpr int kBenchmarkRepetitions = 3;

// The best of kBenchmarkRepetitions timings of std::sort over `count`
// doubles drawn uniformly from [0, 1) (a fresh copy each time).
double SecondsToSortDoubles(int count, std::uint64_t seed);

// The processor's model name from /proc/cpuinfo, or "unknown": every
// benchmark prints it, since figures compare only on one machine.
std::string ProcessorModel();

// Seconds elapsed since `start`.
inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace foa::bench
