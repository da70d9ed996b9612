#include "foa/filters/filter_bank.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <utility>

#include "foa/check.h"
#include "foa/parallel.h"

namespace foa::filters {
namespace {

// SplitMix64's finaliser: nearby ids give unrelated seeds.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

FilterBank::FilterBank(FilterOptions options, int num_threads)
    : options_(std::move(options)), num_threads_(num_threads) {
  std::string why;
  FOA_CHECK(options_.IsValid(&why)) << why;
  FOA_CHECK(num_threads >= 1) << "num_threads = " << num_threads;
}

FilterBank::~FilterBank() = default;
FilterBank::FilterBank(FilterBank&&) noexcept = default;
FilterBank& FilterBank::operator=(FilterBank&&) noexcept = default;

FilterBank::TargetId FilterBank::Add(const TargetBelief& prior) {
  const TargetId id = next_id_++;
  FilterOptions options = options_;
  // SplitMix64 over the ids: the finaliser of the mixed seed plus the id.
  options.particle.seed = Mix(Mix(options_.particle.seed) + static_cast<std::uint64_t>(id));
  filters_.push_back(MakeFilter(options, prior));
  ids_.push_back(id);
  return id;
}

void FilterBank::Remove(TargetId id) {
  const int position = PositionOf(id);
  FOA_CHECK(position >= 0) << "target " << id << " is not in the bank";
  filters_.erase(filters_.begin() + position);
  ids_.erase(ids_.begin() + position);
}

int FilterBank::PositionOf(TargetId id) const {
  // Ids ascend with the position: Add() appends, Remove() keeps the order.
  const auto it = std::lower_bound(ids_.begin(), ids_.end(), id);
  return it != ids_.end() && *it == id ? static_cast<int>(it - ids_.begin()) : -1;
}

void FilterBank::Predict(double dt) {
  FOA_CHECK(dt >= 0) << "dt " << dt;
  ForEachTarget([&](int k) { filters_[k]->Predict(dt); });
}

void FilterBank::Predict(double dt, std::span<const ControlInput> controls) {
  FOA_CHECK(dt >= 0) << "dt " << dt;
  FOA_CHECK(static_cast<int>(controls.size()) == size())
      << controls.size() << " control inputs for " << size() << " targets";
  ForEachTarget([&](int k) { filters_[k]->Predict(dt, controls[k]); });
}

std::vector<UpdateReport> FilterBank::Update(
    std::span<const std::vector<Measurement>> measurements) {
  FOA_CHECK(static_cast<int>(measurements.size()) == size())
      << measurements.size() << " measurement lists for " << size() << " targets";
  std::vector<UpdateReport> reports(filters_.size());
  ForEachTarget([&](int k) { reports[k] = filters_[k]->Update(measurements[k]); });
  return reports;
}

UpdateReport FilterBank::Update(TargetId id, std::span<const Measurement> measurements) {
  const int position = PositionOf(id);
  FOA_CHECK(position >= 0) << "no target " << id << " in the bank";
  return filters_[position]->Update(measurements);
}

std::vector<TargetBelief> FilterBank::Beliefs() const {
  std::vector<TargetBelief> beliefs;
  WriteBeliefs(beliefs);
  return beliefs;
}

void FilterBank::WriteBeliefs(std::vector<TargetBelief>& beliefs) const {
  beliefs.resize(filters_.size());
  ForEachTarget([&](int k) { filters_[k]->WriteBelief(beliefs[k]); });
}

void FilterBank::ForEachTarget(const std::function<void(int)>& task) const {
  std::exception_ptr failure;
  std::mutex failure_mutex;
  ParallelFor(size(), num_threads_, [&](int k) {
    try {
      task(k);
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  });
  if (failure) std::rethrow_exception(failure);
}

}  // namespace foa::filters
