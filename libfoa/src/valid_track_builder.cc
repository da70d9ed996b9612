#include "foa/valid_track_builder.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <mutex>
#include <vector>

#include "foa/check.h"
#include "foa/input_error.h"
#include "foa/parallel.h"
#include "internal/visibility_index.h"

namespace foa {

bool ValidTrackBuilder::Options::IsValid(std::string* why) const {
  if (!(threshold >= 0)) {
    if (why != nullptr) *why = "threshold: must be >= 0";
    return false;
  }
  if (num_threads < 1) {
    if (why != nullptr) *why = "num_threads: must be >= 1";
    return false;
  }
  if (max_pairs_per_target < 1 || max_candidates < 1) {
    if (why != nullptr) *why = "max_pairs_per_target and max_candidates: must be >= 1";
    return false;
  }
  return true;
}

ValidTrackBuilder::ValidTrackBuilder(Options options) : options_(options) {
  std::string why;
  FOA_CHECK(options_.IsValid(&why)) << why;
}

CandidateSet ValidTrackBuilder::Build(const Scene& scene, std::span<const TargetBelief> beliefs,
                                      const ErrorMetric& metric, Summary* summary) const {
  CandidateSet candidates;
  Workspace workspace;
  Build(scene, beliefs, metric, &candidates, &workspace, summary);
  return candidates;
}

void ValidTrackBuilder::Build(const Scene& scene, std::span<const TargetBelief> beliefs,
                              const ErrorMetric& metric, CandidateSet* candidates,
                              Workspace* workspace, Summary* summary) const {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const int num_targets = static_cast<int>(beliefs.size());
  // Each thread appends its targets' kept tracks to its own list; target k's
  // are run_length[k] tracks from run_start[k] in list run_list[k] (none
  // for a target in no batch), and runs[k] once no list grows any more.
  std::vector<int>& run_list = workspace->run_list_;
  std::vector<std::int64_t>& run_start = workspace->run_start_;
  std::vector<std::span<const CandidateTrack>>& runs = workspace->runs_;
  run_list.assign(num_targets, 0);
  run_start.assign(num_targets, 0);
  runs.resize(num_targets);  // every entry is set once the lists stop growing
  std::vector<std::int64_t> run_length(num_targets, 0);
  const double keep_up_to = std::min(options_.threshold, kMaxTrackError);
  std::atomic<long long> kept{0};
  std::atomic<long long> pairs_rated{0};
  std::atomic<long long> metric_nanoseconds{0};
  auto too_big = [](int target, const std::string& what) {
    return InputError("scene", "/targets/" + std::to_string(target), what);
  };

  // Targets are handed out one at a time from a shared counter. A thread
  // finds the sensors that see each of its targets (through the index: only
  // those in reach, tested only against the occluders in their way) and
  // gathers them into a batch, which it hands the metric in one
  // EvaluateBatch call when the batch holds `chunk` targets or one more
  // target's pairs would take it past kBatchPairs (so that its scratch stays
  // in cache) or max_pairs_per_target (so that it is never more than one
  // target's may be). Each target writes only its own run, so the result
  // does not depend on the thread count or the batching.
  const internal::VisibilityIndex index(scene);
  const int num_threads = std::max(1, std::min(options_.num_threads, num_targets));
  // One chunk for one thread; several a thread otherwise, so that a thread
  // whose targets cost more does not hold up the others.
  constexpr int kChunksPerThread = 4;
  const int num_chunks = num_threads == 1 ? 1 : kChunksPerThread * num_threads;
  const int chunk = std::max(1, (num_targets + num_chunks - 1) / num_chunks);
  constexpr long long kBatchPairs = 1 << 18;
  struct Batch {
    std::vector<int> targets;
    std::vector<int> sensors;
    std::vector<std::int64_t> sensor_begin = {0};
    std::vector<std::int64_t> pair_begin = {0};
    std::vector<double> errors;
  };
  // Rates a batch's pairs, appends those within the threshold to
  // `kept_tracks` (list number `list`), empties the batch.
  auto evaluate = [&](Batch& batch, int list, std::vector<CandidateTrack>& kept_tracks,
                      long long* nanoseconds) {
    if (batch.targets.empty()) return;
    batch.errors.assign(static_cast<std::size_t>(batch.pair_begin.back()), 0.0);
    const auto metric_start = Clock::now();
    metric.EvaluateBatch(scene, {.beliefs = beliefs,
                                 .targets = batch.targets,
                                 .sensors = batch.sensors,
                                 .sensor_begin = batch.sensor_begin,
                                 .pair_begin = batch.pair_begin,
                                 .errors = batch.errors});
    *nanoseconds += std::chrono::nanoseconds(Clock::now() - metric_start).count();
    pairs_rated += batch.pair_begin.back();
    for (std::size_t t = 0; t < batch.targets.size(); ++t) {
      const int target = batch.targets[t];
      const std::span<const int> visible(batch.sensors.data() + batch.sensor_begin[t],
                                         batch.sensors.data() + batch.sensor_begin[t + 1]);
      const double* errors = batch.errors.data() + batch.pair_begin[t];
      const std::size_t first = kept_tracks.size();
      for (std::size_t i = 0; i < visible.size(); ++i) {
        for (std::size_t j = i + 1; j < visible.size(); ++j) {
          const double error = *errors++;
          FOA_CHECK(!std::isnan(error) && error >= 0)
              << "the metric rated sensors (" << visible[i] << ", " << visible[j] << ") on target "
              << target << " at " << error << "; a metric returns a value >= 0 or +inf";
          if (error <= keep_up_to) kept_tracks.push_back({visible[i], visible[j], target, error});
        }
      }
      run_list[target] = list;
      run_start[target] = static_cast<std::int64_t>(first);
      run_length[target] = static_cast<std::int64_t>(kept_tracks.size() - first);
      if ((kept += run_length[target]) > options_.max_candidates) {
        throw too_big(target,
                      "more than " + std::to_string(options_.max_candidates) +
                          " candidates in all (ValidTrackBuilder::Options::max_candidates)");
      }
    }
    batch.targets.clear();
    batch.sensors.clear();
    batch.sensor_begin.resize(1);
    batch.pair_begin.resize(1);
  };
  // Adds one target to the batch, evaluating the batch first when it is full.
  auto add_target = [&](int target, Batch& batch, int list,
                        std::vector<CandidateTrack>& kept_tracks, std::vector<int>& visible,
                        internal::VisibilityIndex::Scratch& scratch, long long* nanoseconds) {
    index.SensorsSeeing(beliefs[target].mean, &visible, &scratch);
    const long long pairs = NumPairs(visible.size());
    if (pairs > options_.max_pairs_per_target) {
      throw too_big(target, "seen by " + std::to_string(visible.size()) + " sensors, whose " +
                                std::to_string(pairs) + " pairs exceed the limit of " +
                                std::to_string(options_.max_pairs_per_target) +
                                " (ValidTrackBuilder::Options::max_pairs_per_target)");
    }
    if (pairs == 0) return;
    if (static_cast<int>(batch.targets.size()) == chunk ||
        batch.pair_begin.back() + pairs > std::max(kBatchPairs, pairs) ||
        batch.pair_begin.back() + pairs > options_.max_pairs_per_target) {
      evaluate(batch, list, kept_tracks, nanoseconds);
    }
    batch.targets.push_back(target);
    batch.sensors.insert(batch.sensors.end(), visible.begin(), visible.end());
    batch.sensor_begin.push_back(static_cast<std::int64_t>(batch.sensors.size()));
    batch.pair_begin.push_back(batch.pair_begin.back() + pairs);
  };

  // Targets in the index's cell order, so that each thread's next target
  // mostly asks about the cells its last one did; each still records its
  // own run.
  std::vector<Vec2> means(num_targets);
  for (int k = 0; k < num_targets; ++k) means[k] = beliefs[k].mean;
  const std::vector<int> order = index.GridOrder(means);
  std::atomic<int> next_target{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::vector<std::vector<CandidateTrack>>& lists = workspace->lists_;
  lists.resize(num_threads);
  for (std::vector<CandidateTrack>& list : lists) list.clear();
  auto worker = [&](int list) {
    Batch batch;
    std::vector<int> visible;
    internal::VisibilityIndex::Scratch scratch;
    long long nanoseconds = 0;  // this thread's time in the metric
    try {
      for (int next = next_target++; next < num_targets; next = next_target++) {
        add_target(order[next], batch, list, lists[list], visible, scratch, &nanoseconds);
      }
      evaluate(batch, list, lists[list], &nanoseconds);
      metric_nanoseconds += nanoseconds;
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next_target = num_targets;
    }
  };
  ParallelFor(num_threads, num_threads, worker);
  if (failure) std::rethrow_exception(failure);

  // The runs in target order.
  for (int k = 0; k < num_targets; ++k) {
    runs[k] = {lists[run_list[k]].data() + run_start[k], static_cast<std::size_t>(run_length[k])};
  }
  candidates->Rebuild(scene.num_sensors(), runs);
  if (summary != nullptr) {
    summary->pairs_rated = pairs_rated;
    summary->candidates = candidates->size();
    summary->metric_seconds = 1e-9 * static_cast<double>(metric_nanoseconds);
    summary->seconds = std::chrono::duration<double>(Clock::now() - start).count();
  }
}

}  // namespace foa
