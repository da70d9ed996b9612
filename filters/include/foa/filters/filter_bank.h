// FilterBank: one filter per target, stepped together — the tracker's side
// of the focus-of-attention loop, whose beliefs feed AttentionPlanner:
//
//   foa::filters::FilterBank bank(options, /*num_threads=*/2);
//   for (const foa::TargetBelief& prior : priors) bank.Add(prior);
//   for (;;) {
//     bank.Predict(dt);            // or bank.Predict(dt, odometry): a control input per target
//     const std::vector<foa::TargetBelief> beliefs = bank.Beliefs();
//     foa::AttentionPlanner::Summary plan = planner.Plan(scene, beliefs);
//     ...  // measurements[k] from the pair of the target at position k
//     bank.Update(measurements);
//   }
//
// Targets come and go between steps: Add() appends one, Remove() deletes
// one and moves the later ones up a position. Each has an id that is never
// reused, so a tracker can follow its tracks across removals (ids(),
// PositionOf()).
//
// Warnings:
//  1. Deterministic for any thread count: the filters step independently,
//     and target id i's particle filter draws from its own stream, seeded
//     from (options.particle.seed, i). Two banks with the same options and
//     the same additions draw the same streams (common random numbers).
//  2. Every filter is built by MakeFilter(options, prior): any of the four
//     kinds. Options and priors are checked there (FOA_CHECK).
//  3. Not thread-safe: one caller at a time; the bank parallelises inside.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "foa/filters/filter.h"
#include "foa/filters/filter_factory.h"
#include "foa/target_belief.h"

namespace foa::filters {

class FilterBank {
 public:
  using TargetId = long long;

  // At most num_threads >= 1 threads step the filters, the caller's
  // included, on foa's shared pool (foa/parallel.h).
  explicit FilterBank(FilterOptions options, int num_threads = 1);
  ~FilterBank();
  FilterBank(FilterBank&&) noexcept;
  FilterBank& operator=(FilterBank&&) noexcept;

  // A new target at the last position, with its prior; returns its id.
  TargetId Add(const TargetBelief& prior);
  // Removes the target `id` (FOA_CHECK that it is here).
  void Remove(TargetId id);

  int size() const { return static_cast<int>(filters_.size()); }
  // The id of the target at each position.
  std::span<const TargetId> ids() const { return ids_; }
  // The position of target `id`, or -1 when it is not (or no longer) here.
  int PositionOf(TargetId id) const;

  // Every filter predicts dt >= 0 seconds ahead.
  void Predict(double dt);
  // The same with a control input per target, controls[k] for position k
  // (size() entries; a default ControlInput for a target with none): the
  // displacement (random walk) or acceleration (constant velocity) over the
  // step and its noise (filter.h).
  void Predict(double dt, std::span<const ControlInput> controls);
  // Every filter fuses its measurements, measurements[k] for position k
  // (size() entries; an empty one for a target nothing measured).
  std::vector<UpdateReport> Update(std::span<const std::vector<Measurement>> measurements);
  // Target `id` alone fuses `measurements`, on the calling thread (FOA_CHECK
  // that it is here): for a tracker whose measurements come one target at a
  // time.
  UpdateReport Update(TargetId id, std::span<const Measurement> measurements);
  // The filter at `position`.
  Filter& filter(int position) { return *filters_[position]; }

  // Every filter's belief, by position: the planner's input.
  std::vector<TargetBelief> Beliefs() const;
  // The same into `beliefs` (resized to size()), reusing each belief's
  // storage (Filter::WriteBelief): a loop that keeps one vector allocates
  // no particles after its first step.
  void WriteBeliefs(std::vector<TargetBelief>& beliefs) const;

 private:
  // task(k) for every position, in parallel; the first exception a task
  // throws is rethrown here, after all have run.
  void ForEachTarget(const std::function<void(int)>& task) const;

  FilterOptions options_;
  int num_threads_;
  std::vector<std::unique_ptr<Filter>> filters_;
  std::vector<TargetId> ids_;
  TargetId next_id_ = 0;
};

}  // namespace foa::filters
