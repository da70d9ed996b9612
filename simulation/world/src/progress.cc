#include "foa/simulation/progress.h"

#include <algorithm>
#include <utility>

namespace foa::simulation {

ProgressMeter::ProgressMeter(ProgressCallback callback, long long total)
    : callback_(std::move(callback)), total_(total), every_(std::max(1LL, total / 100)) {}

void ProgressMeter::Advance(long long units) {
  const long long before = done_.fetch_add(units);
  const long long after = before + units;
  // Report when this call crossed a multiple of every_, short of the end.
  if (!callback_ || after >= total_ || after / every_ == before / every_) return;
  std::lock_guard<std::mutex> lock(report_);
  // Two threads may cross thresholds at once; report rising values only.
  if (after <= reported_) return;
  reported_ = after;
  callback_(after, total_);
}

void ProgressMeter::Finish() {
  if (!callback_) return;
  std::lock_guard<std::mutex> lock(report_);
  callback_(total_, total_);
}

}  // namespace foa::simulation
