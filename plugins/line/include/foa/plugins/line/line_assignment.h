// Line assignment: the arithmetic shared by every cameras-on-a-line
// assigner (paper 3.2), on flat arrays — camera positions along the line and
// target depths (distances to the line) — so that the benchmark times
// exactly the code the assigners run.
//
// Every line assigner has the same three steps:
//  1. SortLine(): choose what is tracked. With S cameras and T targets of
//     depth > 0, k = min(T, floor(S / 2)) tracks: the k shallowest targets
//     and the k leftmost plus the k rightmost cameras (why these is below);
//  2. a pairing of those 2k cameras — Table 1's c_i with c_{k+i}
//     (Table1Pairs()), greedy's nested pairs, a maximum matching, the PTAS's
//     best edge-type matrix;
//  3. AssignByDepth(), Lemma 4: the deepest target takes the longest
//     baseline, the next deepest the next longest, and so on — for a fixed
//     pairing the least sum of Z / b and the least maximum Z / b at once
//     (exchanging the targets of two pairs that break the order lowers both).
//
//   std::vector<double> positions = {0, 1, 3, 7};   // cameras along the line, m
//   std::vector<double> depths = {1, 5};            // targets' distances to it, m
//   std::vector<foa::plugins::SensorTriple> tracks = foa::plugins::AssignTable1(positions, depths);
//   // {1, 3, 1}: cameras at 1 and 7 (baseline 6) for the depth-5 target;
//   // {0, 2, 0}: cameras at 0 and 3 (baseline 3) for the depth-1 target.
//
// Why the k shallowest targets and the 2k outermost cameras. The objectives
// rank the count first (assigner.h), and with every pair allowed k is the
// most tracks. Among k-track solutions:
//  * targets: replacing a tracked target by a shallower untracked one, on the
//    same pair, lowers its Z / b, so an optimum tracks the k shallowest;
//  * cameras: an optimum can be uncrossed so that every pair joins one of
//    its k left cameras to one of its k right cameras (two pairs on the same
//    side exchange partners without shortening either sorted baseline). Then
//    moving its i-th camera from the left to the i-th camera from the left of
//    ALL cameras, and likewise on the right, only lengthens every pair. So
//    some optimum uses exactly the 2k outermost cameras, and an algorithm's
//    ratio on those is its ratio on the whole instance: Table 1's factor 2
//    (Theorem 7) survives spare and odd camera counts.
// Targets of depth 0 (on the cameras' line) are never chosen: every pair
// rates them +inf (stereo_metric.h), so they cannot be tracked.
//
// Running time: SortLine() sorts the S positions and T depths, and
// AssignByDepth() the k baselines, with AscendingOrder() (a radix sort):
// O(S + T), about twice a std::sort of T doubles for S = 2T
// (bench/runs/line_benchmark.h measures it).
#pragma once

#include <span>
#include <vector>

#include "foa/plugins/geometric/sensor_triple.h"

namespace foa::plugins {

// What a line assigner tracks, sorted. Camera and target values are indices
// into the caller's arrays.
struct SortedLine {
  // The 2k cameras used, by ascending position: the k leftmost, then the k
  // rightmost of all cameras.
  std::vector<int> cameras;
  std::vector<double> positions;  // positions[i] is that of cameras[i]
  // The k targets tracked — the k shallowest of depth > 0 — deepest first.
  std::vector<int> targets;
  std::vector<double> depths;  // depths[j] is that of targets[j], descending

  int num_pairs() const { return static_cast<int>(targets.size()); }
};

// Step 1 (see the header comment). `positions` in any order; `depths` >= 0.
SortedLine SortLine(std::span<const double> positions, std::span<const double> depths);

// Two cameras of a SortedLine, by index into SortedLine::cameras.
struct CameraPair {
  int left = 0;
  int right = 0;
};

// Table 1's pairing of 2k sorted cameras: c_i with c_{k+i}, i < k.
std::vector<CameraPair> Table1Pairs(int num_pairs);

// Lemma 4: pairs sorted by descending baseline meet the targets deepest
// first (equal baselines in reverse pair order: the errors are the same).
// One triple per pair, in that order; sensor_a and sensor_b are the pair's
// cameras in the caller's indices. `pairs` must use each camera of `line` at
// most once, line.num_pairs() of them.
std::vector<SensorTriple> AssignByDepth(const SortedLine& line, std::span<const CameraPair> pairs);

// Table 1 on arrays: SortLine, Table1Pairs, AssignByDepth. The core of
// line-2approx, O(S + T).
std::vector<SensorTriple> AssignTable1(std::span<const double> positions,
                                       std::span<const double> depths);

}  // namespace foa::plugins
