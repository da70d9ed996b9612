// Progress reporting for long runs (STYLE.md §6): the library calls the
// callback, the application draws the bar.
//
//   options.progress = [](long long done, long long total) { DrawBar(done, total); };
//
// Inside the library a ProgressMeter throttles the calls:
//
//   ProgressMeter meter(options.progress, steps);
//   for (...) { ...; meter.Advance(); }   // from any thread
//   meter.Finish();
//
// Warnings:
//  1. The callback is called about a hundred times per run, one call at a
//     time (possibly from a worker thread) with rising values, and once
//     with done == total at the end; it must be cheap and must not throw.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>

namespace foa::simulation {

// `done` of `total` units (steps, usually) are finished.
using ProgressCallback = std::function<void(long long done, long long total)>;

// Calls a ProgressCallback each time another hundredth of the total is done.
class ProgressMeter {
 public:
  // `callback` may be empty: nothing is reported.
  ProgressMeter(ProgressCallback callback, long long total);

  // `units` more are done. Thread-safe.
  void Advance(long long units = 1);
  // Reports done == total.
  void Finish();

 private:
  const ProgressCallback callback_;
  const long long total_;
  const long long every_;
  std::atomic<long long> done_{0};
  std::mutex report_;        // one callback at a time
  long long reported_ = 0;   // the last value reported, under report_
};

}  // namespace foa::simulation
