#include "foa/plugins/line/line_assignment.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "foa/check.h"
#include "line/ascending_order.h"

namespace foa::plugins {

SortedLine SortLine(std::span<const double> positions, std::span<const double> depths) {
  SortedLine line;
  const std::vector<int> by_depth = AscendingOrder(depths);
  // Depth-0 targets sort first; skip them.
  const auto first_trackable = std::find_if(by_depth.begin(), by_depth.end(),
                                            [&depths](int target) { return depths[target] > 0; });
  const int trackable = static_cast<int>(by_depth.end() - first_trackable);
  const int num_cameras = static_cast<int>(positions.size());
  const int k = std::min(trackable, num_cameras / 2);

  line.targets.assign(std::make_reverse_iterator(first_trackable + k),
                      std::make_reverse_iterator(first_trackable));
  line.depths.reserve(k);
  for (int target : line.targets) line.depths.push_back(depths[target]);

  const std::vector<int> by_position = AscendingOrder(positions);
  line.cameras.reserve(2 * k);
  line.cameras.insert(line.cameras.end(), by_position.begin(), by_position.begin() + k);
  line.cameras.insert(line.cameras.end(), by_position.end() - k, by_position.end());
  line.positions.reserve(2 * k);
  for (int camera : line.cameras) line.positions.push_back(positions[camera]);
  return line;
}

std::vector<CameraPair> Table1Pairs(int num_pairs) {
  std::vector<CameraPair> pairs(num_pairs);
  for (int i = 0; i < num_pairs; ++i) pairs[i] = {i, num_pairs + i};
  return pairs;
}

std::vector<SensorTriple> AssignByDepth(const SortedLine& line, std::span<const CameraPair> pairs) {
  const int k = line.num_pairs();
  FOA_CHECK(static_cast<int>(pairs.size()) == k)
      << pairs.size() << " pairs for " << k << " targets";
  std::vector<double> baselines(k);
  for (int p = 0; p < k; ++p) {
    baselines[p] = std::abs(line.positions[pairs[p].right] - line.positions[pairs[p].left]);
  }
  // Ascending baselines, read from the end: the longest first.
  const std::vector<int> by_baseline = AscendingOrder(baselines);
  std::vector<SensorTriple> triples(k);
  for (int j = 0; j < k; ++j) {
    const CameraPair& pair = pairs[by_baseline[k - 1 - j]];
    triples[j] = {line.cameras[pair.left], line.cameras[pair.right], line.targets[j]};
  }
  return triples;
}

std::vector<SensorTriple> AssignTable1(std::span<const double> positions,
                                       std::span<const double> depths) {
  const SortedLine line = SortLine(positions, depths);
  return AssignByDepth(line, Table1Pairs(line.num_pairs()));
}

}  // namespace foa::plugins
