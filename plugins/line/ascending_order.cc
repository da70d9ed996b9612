#include "line/ascending_order.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <utility>
#include <vector>

#include "foa/check.h"
#include "foa/plugins/geometric/huge_page_allocator.h"

namespace foa::plugins {
namespace {

// Six digits of 11 bits cover the 64 bits of a key (the top digit has 9):
// six passes rather than the eight of bytes, with histograms of 2048
// buckets that still fit in the L2 cache.
constexpr int kDigitBits = 11;
constexpr int kDigits = 6;
constexpr int kBuckets = 1 << kDigitBits;

// Digits 3 to 5 are the key's bits 33 to 63. Once only those are left to
// sort by, the key's top 31 bits and the index (< 2^31) share one 64-bit
// word, so the last passes move 8 bytes per key instead of 12.
constexpr int kFirstPackedDigit = 3;
constexpr std::uint64_t kPackedKeyBits = ~std::uint64_t{0} << (kFirstPackedDigit * kDigitBits);
constexpr std::uint64_t kPackedIndexBits = 0xffffffffULL;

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

// A pass's records: a key (or a packed word, whose digits from
// kFirstPackedDigit up are the key's) and its index.
struct Record {
  std::uint64_t key;
  std::uint32_t index;
};

// Work arrays: left uninitialised, as every pass writes all of its output,
// and in huge pages, as their fresh memory's page faults would otherwise
// cost more than the sort (huge_page_allocator.h).
template <typename T>
using WorkArray = std::vector<T, HugePageAllocator<T>>;

// Keys and indices in separate arrays, so that a pass streams 12 bytes per
// key rather than a padded 16-byte pair.
struct WideArrays {
  explicit WideArrays(std::size_t n) : key(n), index(n) {}
  WorkArray<std::uint64_t> key;
  WorkArray<std::uint32_t> index;
};

// One counting-sort pass by `digit`: record read(i) of every i goes to slot
// offsets[its digit]++ through write(slot, record).
template <typename Read, typename Write>
void Scatter(std::size_t n, int digit, std::array<std::uint32_t, kBuckets>& offsets,
             const Read& read, const Write& write) {
  for (std::size_t i = 0; i < n; ++i) {
    const Record record = read(i);
    write(offsets[Digit(record.key, digit)]++, record);
  }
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
  // A digit shared by every key leaves the order as it is: only the others
  // take a pass.
  std::array<int, kDigits> passes;
  int num_passes = 0;
  for (int digit = 0; digit < kDigits; ++digit) {
    if (std::find(counts[digit].begin(), counts[digit].end(), n) == counts[digit].end()) {
      passes[num_passes++] = digit;
    }
  }
  std::vector<int> order(n);
  if (num_passes == 0) {
    std::iota(order.begin(), order.end(), 0);  // all keys equal, or none
    return order;
  }

  // Wide arrays (key, index) while a digit below kFirstPackedDigit is left,
  // packed words after; each pass reads one buffer and writes the other.
  // The packed words reuse the wide key arrays when there are some.
  std::array<std::unique_ptr<WideArrays>, 2> wide;
  std::array<WorkArray<std::uint64_t>, 2> own_packed;
  std::array<std::uint64_t*, 2> packed{};
  for (int which = 0; which < 2; ++which) {
    if (num_passes > 1 && passes[1] < kFirstPackedDigit) {
      wide[which] = std::make_unique<WideArrays>(n);
      packed[which] = wide[which]->key.data();
    } else if (num_passes > 1) {
      own_packed[which].resize(n);
      packed[which] = own_packed[which].data();
    }
  }
  bool read_packed = false;
  for (int pass = 0; pass < num_passes; ++pass) {
    const int digit = passes[pass];
    std::array<std::uint32_t, kBuckets>& offsets = counts[digit];
    std::uint32_t next = 0;
    for (std::uint32_t& bucket : offsets) next += std::exchange(bucket, next);
    const int in = pass % 2;
    const int out = 1 - in;
    const bool last = pass + 1 == num_passes;
    const bool write_packed = !last && passes[pass + 1] >= kFirstPackedDigit;
    // The generic lambdas give one loop per (source, sink) pair.
    auto run = [&](const auto& read) {
      if (last) {
        Scatter(n, digit, offsets, read, [&order](std::uint32_t slot, const Record& record) {
          order[slot] = static_cast<int>(record.index);
        });
      } else if (write_packed) {
        std::uint64_t* to = packed[out];
        Scatter(n, digit, offsets, read, [to](std::uint32_t slot, const Record& record) {
          to[slot] = (record.key & kPackedKeyBits) | record.index;
        });
      } else {
        WideArrays& to = *wide[out];
        Scatter(n, digit, offsets, read, [&to](std::uint32_t slot, const Record& record) {
          to.key[slot] = record.key;
          to.index[slot] = record.index;
        });
      }
    };
    if (pass == 0) {
      run([keys](std::size_t i) {
        return Record{OrderedBits(keys[i]), static_cast<std::uint32_t>(i)};
      });
    } else if (read_packed) {
      const std::uint64_t* from = packed[in];
      run([from](std::size_t i) {
        return Record{from[i], static_cast<std::uint32_t>(from[i] & kPackedIndexBits)};
      });
    } else {
      const WideArrays& from = *wide[in];
      run([&from](std::size_t i) { return Record{from.key[i], from.index[i]}; });
    }
    read_packed = write_packed;
  }
  return order;
}

}  // namespace foa::plugins
