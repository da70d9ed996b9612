// HugePageAllocator: a std::allocator for the geometric assigners' arrays of
// millions of elements, backed by transparent huge pages where the system
// offers them, and leaving arithmetic elements uninitialised.
//
// An assigner on 10^6 targets fills tens of megabytes of fresh memory per
// call. Each first touch of a 4 KiB page is a page fault, and on a virtual
// machine those faults took most of `foa bench line` and `foa bench circle`
// (docs/PERFORMANCE.md). Allocations of 2 MiB and more are aligned to 2 MiB
// and marked for huge pages (Linux madvise), 512 times fewer faults; smaller
// ones come from malloc.
//
//   std::vector<std::uint64_t, HugePageAllocator<std::uint64_t>> keys(n);  // not zeroed
//   std::vector<Slot, HugePageAllocator<Slot>> slots(n);   // Slot's own initialisers
//
// Warnings:
//  1. A default-constructed element is default-initialised: arithmetic
//     types and plain structs without initialisers hold garbage until
//     written, unlike std::allocator's value-initialised ones.
//  2. Huge pages are a hint: where the kernel declines (THP "never", no
//     Linux), the memory is ordinary, and only the speed differs.
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace foa::plugins {

namespace internal {
// `bytes` of memory aligned for any type (2 MiB when bytes >= 2 MiB);
// throws std::bad_alloc. Release with FreeLarge.
void* AllocateLarge(std::size_t bytes);
void FreeLarge(void* memory) noexcept;
}  // namespace internal

template <typename T>
class HugePageAllocator {
 public:
  using value_type = T;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(internal::AllocateLarge(n * sizeof(T)));
  }
  void deallocate(T* memory, std::size_t) noexcept { internal::FreeLarge(memory); }

  // Default-initialisation for no arguments (warning 1); otherwise as
  // std::allocator.
  template <typename U>
  void construct(U* place) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(place)) U;
  }
  template <typename U, typename... Args>
  void construct(U* place, Args&&... args) {
    ::new (static_cast<void*>(place)) U(std::forward<Args>(args)...);
  }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace foa::plugins
