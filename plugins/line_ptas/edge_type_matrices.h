// Edge-type matrices: the objects the paper's PTAS for equidistant cameras
// enumerates (section 3.2.4, Table 2, Fig. 6-7).
//
// The k left cameras of a line are cut into q blocks L_1..L_q of consecutive
// cameras, the k right cameras likewise into R_1..R_q. A pair joining a
// camera of L_i to one of R_j has type (i, j), and a pairing of the left
// cameras with the right ones has the q x q matrix T of its type counts:
// non-negative integers whose row i sums to |L_i| and column j to |R_j|.
// The PTAS tries every such T; ComputeCameraPairs() turns one into a
// pairing, block by block, leftmost unmarked cameras first.
//
//   std::vector<int> sizes = foa::plugins::BlockSizes(/*items=*/8, /*blocks=*/2);  // {4, 4}
//   foa::plugins::ForEachEdgeTypeMatrix(sizes, sizes, [&](std::span<const int> t) {
//     std::vector<foa::plugins::CameraPair> pairs = foa::plugins::ComputeCameraPairs(t, sizes);
//     return true;   // false stops the enumeration
//   });
//
// How many there are (the PTAS's real running time): the q x q contingency
// tables with the given margins. For margins all p = k / q the count is a
// polynomial in p of degree (q - 1)^2 — the paper's "O(n^(q^2)) vectors" is
// an upper bound — e.g. for q = 4: 24 (p = 1), 282 (2), 2,008 (3),
// 10,147 (4), 132,724 (6), 5,045,326 (10); for q >= k (blocks of one camera)
// it is k!.
//
// Warnings:
//  1. Matrices are q x q, row-major, rows the left blocks.
//  2. CountEdgeTypeMatrices() enumerates: as slow as the enumeration.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "foa/plugins/line/line_assignment.h"

namespace foa::plugins {

// `items` consecutive items in `blocks` blocks (1 <= blocks <= items, or
// blocks >= 1 and items == 0) whose sizes differ by at most one, the larger
// ones first: BlockSizes(10, 4) = {3, 3, 2, 2}.
std::vector<int> BlockSizes(int items, int blocks);

// Calls visit(T) for every non-negative integer matrix T with row sums
// `rows` and column sums `columns` (equal totals), in lexicographic order
// of the row-major entries; stops early when visit returns false. Returns
// false when stopped early. O(q^2) per matrix: the entries are bounded
// below as well as above, so every branch ends in a matrix.
bool ForEachEdgeTypeMatrix(std::span<const int> rows, std::span<const int> columns,
                           const std::function<bool(std::span<const int>)>& visit);

// The number of such matrices.
long long CountEdgeTypeMatrices(std::span<const int> rows, std::span<const int> columns);

// Table 2's ComputeCameraPairs: for i = 1..q, for j = 1..q, T(i, j) times
// pair the leftmost unmarked camera of L_i with the leftmost unmarked one of
// R_j. Cameras are numbered as in a SortedLine of k pairs: 0..k-1 the left
// ones, k..2k-1 the right ones, blocks of `block_sizes` in order on each
// side. O(k + q^2).
std::vector<CameraPair> ComputeCameraPairs(std::span<const int> matrix,
                                           std::span<const int> block_sizes);

}  // namespace foa::plugins
