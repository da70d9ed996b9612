#include "line_ptas/edge_type_matrices.h"

#include <algorithm>
#include <numeric>

#include "foa/check.h"

namespace foa::plugins {
namespace {

// Fills the matrix cell by cell. Cell (i, j) may hold any v with
//   v <= row_left[i] and v <= column_left[j], and
//   v >= row_left[i] - (what the columns after j can still take) and
//   v >= column_left[j] - (what the rows after i still need),
// so that the rest of row i and of column j can always be completed.
class Enumerator {
 public:
  Enumerator(std::span<const int> rows, std::span<const int> columns,
             const std::function<bool(std::span<const int>)>& visit)
      : q_(static_cast<int>(rows.size())),
        row_left_(rows.begin(), rows.end()),
        column_left_(columns.begin(), columns.end()),
        matrix_(static_cast<std::size_t>(q_) * q_, 0),
        visit_(visit) {}

  bool Run() { return Fill(0); }

 private:
  bool Fill(int cell) {
    if (cell == q_ * q_) return visit_(matrix_);
    const int i = cell / q_;
    const int j = cell % q_;
    int columns_after = 0;
    for (int c = j + 1; c < q_; ++c) columns_after += column_left_[c];
    int rows_after = 0;
    for (int r = i + 1; r < q_; ++r) rows_after += row_left_[r];
    const int high = std::min(row_left_[i], column_left_[j]);
    const int low = std::max({0, row_left_[i] - columns_after, column_left_[j] - rows_after});
    for (int v = low; v <= high; ++v) {
      matrix_[cell] = v;
      row_left_[i] -= v;
      column_left_[j] -= v;
      const bool go_on = Fill(cell + 1);
      row_left_[i] += v;
      column_left_[j] += v;
      if (!go_on) return false;
    }
    matrix_[cell] = 0;
    return true;
  }

  int q_;
  std::vector<int> row_left_;
  std::vector<int> column_left_;
  std::vector<int> matrix_;
  const std::function<bool(std::span<const int>)>& visit_;
};

}  // namespace

std::vector<int> BlockSizes(int items, int blocks) {
  FOA_CHECK(blocks >= 1 && (blocks <= items || items == 0))
      << items << " items in " << blocks << " blocks";
  std::vector<int> sizes(blocks, items / blocks);
  for (int b = 0; b < items % blocks; ++b) ++sizes[b];
  return sizes;
}

bool ForEachEdgeTypeMatrix(std::span<const int> rows, std::span<const int> columns,
                           const std::function<bool(std::span<const int>)>& visit) {
  FOA_CHECK(rows.size() == columns.size() && !rows.empty())
      << rows.size() << " rows and " << columns.size() << " columns";
  FOA_CHECK(std::accumulate(rows.begin(), rows.end(), 0) ==
            std::accumulate(columns.begin(), columns.end(), 0))
      << "the row and column sums differ";
  return Enumerator(rows, columns, visit).Run();
}

long long CountEdgeTypeMatrices(std::span<const int> rows, std::span<const int> columns) {
  long long count = 0;
  ForEachEdgeTypeMatrix(rows, columns, [&count](std::span<const int>) {
    ++count;
    return true;
  });
  return count;
}

std::vector<CameraPair> ComputeCameraPairs(std::span<const int> matrix,
                                           std::span<const int> block_sizes) {
  const int q = static_cast<int>(block_sizes.size());
  FOA_CHECK(static_cast<int>(matrix.size()) == q * q) << matrix.size() << " entries, q = " << q;
  const int k = std::accumulate(block_sizes.begin(), block_sizes.end(), 0);
  // The next unmarked camera of each block: left blocks from 0, right ones from k.
  std::vector<int> next_left(q);
  std::vector<int> next_right(q);
  for (int b = 0, start = 0; b < q; start += block_sizes[b], ++b) {
    next_left[b] = start;
    next_right[b] = k + start;
  }
  std::vector<CameraPair> pairs;
  pairs.reserve(k);
  for (int i = 0; i < q; ++i) {
    for (int j = 0; j < q; ++j) {
      for (int m = 0; m < matrix[i * q + j]; ++m) {
        pairs.push_back({next_left[i]++, next_right[j]++});
      }
    }
  }
  FOA_CHECK(static_cast<int>(pairs.size()) == k)
      << "the matrix pairs " << pairs.size() << " cameras of " << k;
  return pairs;
}

}  // namespace foa::plugins
