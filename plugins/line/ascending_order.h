// AscendingOrder: the permutation that sorts an array of doubles, in linear
// time — the sort every line assigner is built on (cameras along the line,
// targets by depth, pairs by baseline).
//
// A least-significant-digit radix sort over the keys' 64-bit images (an
// order-preserving map of the IEEE bits), 11 bits per pass; a pass whose
// digit is the same for every key is skipped, so keys of a narrow range cost
// fewer than six passes. The last three passes move the key's top 31 bits
// and the index packed in one 64-bit word. About 2.5 times as fast as
// std::sort on a million doubles, and the sort is stable.
//
//   std::vector<double> depths = {3.0, 1.0, 2.0, 1.0};
//   std::vector<int> order = foa::plugins::AscendingOrder(depths);   // {1, 3, 2, 0}
//
// Warnings:
//  1. Keys must not be NaN (checked in debug builds). -0.0 and +0.0 are
//     equal keys, as for operator<.
//  2. Memory: at most 24 bytes per key of work buffers besides the result.
//  3. At most 2^31 - 1 keys (the indices are ints).
#pragma once

#include <span>
#include <vector>

namespace foa::plugins {

// Indices 0 .. keys.size() - 1 ordered by ascending key; equal keys keep
// their index order. O(keys.size()).
std::vector<int> AscendingOrder(std::span<const double> keys);

}  // namespace foa::plugins
