#include "line/ascending_order.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>

#include "foa/check.h"

namespace foa::plugins {
namespace {

constexpr int kDigitBits = 8;
constexpr int kDigits = 64 / kDigitBits;
constexpr int kBuckets = 1 << kDigitBits;

// An unsigned image of `value` that orders as the doubles do: a positive
// double's bits order like its value once the sign bit is set; a negative
// one's order reversed, so all its bits are flipped. Adding +0.0 turns -0.0
// into +0.0, so the two zeros map to one key.
std::uint64_t OrderedBits(double value) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(value + 0.0);
  return (bits >> 63) != 0 ? ~bits : bits | (std::uint64_t{1} << 63);
}

int Digit(std::uint64_t key, int digit) {
  return static_cast<int>((key >> (digit * kDigitBits)) & (kBuckets - 1));
}

}  // namespace

std::vector<int> AscendingOrder(std::span<const double> keys) {
  const std::size_t n = keys.size();
  // Every digit's histogram, from one read of the keys.
  std::array<std::array<std::uint32_t, kBuckets>, kDigits> counts{};
  for (std::size_t i = 0; i < n; ++i) {
    FOA_DCHECK(!std::isnan(keys[i])) << "key " << i << " is NaN";
    const std::uint64_t key = OrderedBits(keys[i]);
    for (int digit = 0; digit < kDigits; ++digit) ++counts[digit][Digit(key, digit)];
  }
  // Keys and indices in separate arrays, so each pass streams 12 bytes per
  // key in and out rather than a padded 16-byte pair; left uninitialised,
  // as every pass writes all of its output. The first pass reads the input.
  auto key = std::make_unique_for_overwrite<std::uint64_t[]>(n);
  auto key_out = std::make_unique_for_overwrite<std::uint64_t[]>(n);
  auto index = std::make_unique_for_overwrite<int[]>(n);
  auto index_out = std::make_unique_for_overwrite<int[]>(n);
  bool sorted_any = false;
  for (int digit = 0; digit < kDigits; ++digit) {
    std::array<std::uint32_t, kBuckets>& count = counts[digit];
    // A digit shared by every key leaves the order as it is.
    if (std::find(count.begin(), count.end(), n) != count.end()) continue;
    std::uint32_t next = 0;
    for (std::uint32_t& bucket : count) {
      const std::uint32_t size = bucket;
      bucket = next;  // now the first free slot of the bucket
      next += size;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t k = sorted_any ? key[i] : OrderedBits(keys[i]);
      const std::uint32_t slot = count[Digit(k, digit)]++;
      key_out[slot] = k;
      index_out[slot] = sorted_any ? index[i] : static_cast<int>(i);
    }
    key.swap(key_out);
    index.swap(index_out);
    sorted_any = true;
  }
  std::vector<int> order(n);
  if (sorted_any) {
    std::copy(index.get(), index.get() + n, order.begin());
  } else {
    std::iota(order.begin(), order.end(), 0);  // all keys equal, or none
  }
  return order;
}

}  // namespace foa::plugins
