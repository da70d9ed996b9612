// LinePtasAssigner ("line-ptas"): the paper's EquidistCamsOnALine (Table 2,
// Theorem 13) for equidistant cameras on a line and the error Z / b — cut
// the k left and the k right cameras into q = ceil(1 / epsilon^2) blocks
// each, try every edge-type matrix T (edge_type_matrices.h), pair the
// cameras by ComputeCameraPairs(T), assign the targets by Lemma 4, and keep
// the pairing of least total error.
//
//   foa::plugins::LinePtasAssigner ptas({.epsilon = 0.5});
//   foa::AssignmentResult result = ptas.Solve(
//       {.candidates = candidates, .objective = foa::Objective::kMinError,
//        .scene = &scene, .beliefs = beliefs, .time_limit_seconds = 10});
//   // result.stats.figures "nodes": the edge-type matrices evaluated.
//
// Guarantees, what is proven and what is measured:
//  * Factor 2, always (declared min_error_ratio): the diagonal T, tried
//    first, pairs c_i with c_{k+i} — Table 1 — so the answer's sum of Z / b
//    is never above line-2approx's, and Theorem 7 bounds that. This holds
//    with spare cameras and under the time limit too.
//  * Exact when q >= k: the blocks are single cameras, the matrices are the
//    k! pairings of the left cameras with the right ones, and some optimum
//    is one of those (line_assignment.h).
//  * 1 + O(epsilon) (Theorem 13) for 2n equidistant cameras and n targets.
//    The paper's constants (Lemma 12: short edges carry at most 64 epsilon
//    of the optimum's error) make the bound say something only for
//    epsilon < 1/64, q >= 4096 blocks. Measured instead:
//    line_ptas_assigner_test.cc prints the worst ratio to the exact optimum
//    over seeded instances for several epsilon (worst seen: 1.260 for
//    epsilon = 1, 1.032 for 0.7, 1.025 for 0.5, 1.010 for 0.4, all within
//    1 + epsilon; docs/paper-notes.md) and asserts only the proven bounds.
//
// Running time, honestly: the number of edge-type matrices times
// O(k log k) each. For q blocks of p = k / q cameras that number is a
// polynomial of degree (q - 1)^2 in p (q = 4, epsilon = 0.5: 282 matrices
// for k = 8, 10,147 for k = 16, 5,045,326 for k = 40), so "polynomial for
// fixed epsilon" means about k^9 already at epsilon = 0.5 and k^36 at
// epsilon = 0.4 (q = 7). Give a time limit: when it runs out the best
// pairing so far is returned (status kTimeLimitReached), still within 2.
//
// Counts: k = min(targets, floor(cameras / 2)) tracks on the 2k outermost
// cameras and the k shallowest targets (line_assignment.h). When q does not
// divide k the blocks differ in size by one, the larger ones leftmost on
// each side (BlockSizes()); when q > k, q = k. With spare cameras the chosen 2k are
// two equidistant runs with a gap between them: the factor 2 and exactness
// for q >= k hold, the 1 + O(epsilon) argument of the paper does not apply.
//
// Warnings:
//  1. Preconditions (kPreconditionFailed): those of line-2approx
//     (line_two_approx_assigner.h, warning 1), and equidistant cameras:
//     every gap between neighbouring cameras within kGeometryTolerance x
//     extent of the mean gap.
//  2. Pruning, depth-0 targets and warm starts as line-2approx (warnings
//     2-4 there).
//  3. The figure "nodes" counts the edge-type matrices evaluated, the diagonal
//     one's first evaluation included.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/plugins/geometric/sensor_triple.h"
#include "foa/plugins/line/line_assignment.h"

namespace foa::plugins {

class LinePtasAssigner final : public Assigner {
 public:
  struct Options {
    // epsilon in (0, 1]: q = ceil(1 / epsilon^2) blocks per side (at most
    // one per camera). 1 is Table 1 alone; 0.5 is q = 4.
    double epsilon = 0.5;

    bool IsValid(std::string* why) const;
  };

  LinePtasAssigner() = default;
  // Options must be valid (FOA_CHECK): validate user input with IsValid().
  explicit LinePtasAssigner(Options options);

  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;

 private:
  Options options_;
};

// The number of blocks per side for `num_pairs` pairs: min(num_pairs,
// ceil(1 / epsilon^2)), at least 1.
int PtasBlocks(int num_pairs, double epsilon);

// The search on a SortedLine, the core of line-ptas.
struct LinePtasSearch {
  std::vector<SensorTriple> tracks;  // Lemma 4 on the best pairing found
  double total_error = 0.0;          // its sum of Z / b
  long long matrices = 0;            // edge-type matrices evaluated
  bool complete = true;              // false when the deadline stopped it
};

LinePtasSearch RunLinePtas(
    const SortedLine& line, double epsilon,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

}  // namespace foa::plugins
