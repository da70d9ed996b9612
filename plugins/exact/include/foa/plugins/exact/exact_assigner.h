// ExactAssigner: the proven optimum of an assignment problem, through an
// integer program solved by COIN-OR CBC (branch and bound over LP
// relaxations).
//
// The model (paper 3.5: maximum 3-set packing, each candidate track the set
// {sensor a, sensor b, target}):
//
//   x_t in {0, 1} for every candidate t,
//   sum of x_t over the candidates of sensor s <= 1   for every sensor s,
//   sum of x_t over the candidates of target k <= 1   for every target k.
//
// Both objectives share one optimum (assigner.h): the most tracks, then the
// least total error. The assigner finds it in two phases, which keeps each
// objective well scaled (a single weighted objective such as
// sum (M - error_t) x_t needs a big M and loses the error digits):
//   0. a seed: the better of the warm start (problem.initial) completed
//      greedily and the "lagrangian" answer grown from it (its count at
//      least 2-local's), whose certificate brings sensor prices, the LP
//      relaxation's optimal duals whenever its LP solved
//      (lagrangian_assigner.h); when the seed reaches the trivial bound (no
//      more tracks than the targets, nor than half the sensors, that have a
//      candidate) or the prices' count bound, phase 1 is skipped. Those
//      prices are also the answer's certificate (result.certificate and
//      stats.upper_bound, lower_bound, gap), so an answer stopped by the
//      time limit is proven at least as close as the seed;
//   1. maximise sum x_t, cut off at the seed's count (only packings with a
//      track more are searched for): a pure integer objective, so CBC
//      prunes by whole tracks; its optimum is the largest count, count*;
//   2. add the row sum x_t = count* and minimise sum error_t x_t, from the
//      best packing so far (a MIP start) and cut off at its total error.
// Each phase's program holds only the candidates that the prices leave in
// play (reduced-cost fixing, assignment_bound.h: any other is in no packing
// with a track more than the seed, resp. in no packing of count* tracks
// within the best packing's error). On the near-integral programs of
// scattered cameras that leaves a few percent of the candidates
// (docs/PERFORMANCE.md), and a proof over them is a proof over all.
// On programs of up to 20,000 candidates each phase first solves its LP
// relaxation with Clp alone, which settles most small programs in
// milliseconds: in phase 1 the floor of the relaxation's count bounds the
// count, reached by the seed or by the relaxation's solution rounded (its
// candidates by descending x, each that conflicts with none taken); in
// phase 2 an integral relaxation is the least error, and so is a packing
// within 1e-9 of its optimum. Only what that leaves open goes to the driver.
// The driver is CBC's standalone one (CbcMain1, the code of the `cbc`
// program, at its default settings): integer preprocessing, cut generators
// with their management (clique cuts matter most for 3-set packing), the
// primal heuristics (feasibility pump, RINS, diving...) and strong
// branching. scripts/compare-cbc.sh runs it against the `cbc` program on
// the same programs; docs/PERFORMANCE.md has the figures.
//
// Use it on instances of up to a few hundred targets and tens of thousands
// of candidates (seconds to a minute on the scattered-camera family of
// docs/PERFORMANCE.md), and as the oracle the tests hold the other
// assigners to. For larger steps use "greedy" or "2-local", or give a time
// limit.
//
//   foa::plugins::ExactAssigner exact;
//   foa::AssignmentResult result = exact.Solve({.candidates = candidates});
//   // result.stats.proven_optimal == true: no packing has more tracks, and
//   // none with as many tracks has less total error.
//
// Guarantee and running time: exact (ratio 1 for both objectives) whenever
// stats.proven_optimal is true; otherwise (time limit) never worse than the
// seed: no fewer tracks than greedy, 2-local and the warm start, and at
// equal count no more total error. Maximum 3-set packing is NP-hard (paper
// 3.5; Garey and Johnson: set packing stays NP-complete with sets of size
// 3), so the worst case is exponential in the number of candidates; each
// branch-and-bound node costs an LP solve.
//
// Warnings:
//  1. Time limit: problem.time_limit_seconds is the budget of the whole
//     Solve(), shared by the seed (which gets half) and both phases (phase 2
//     gets what phase 1 left). When it runs out the answer is the better of CBC's incumbent
//     and the seed, status kTimeLimitReached, stats.proven_optimal false.
//     Every LP solve stops after the first simplex iteration past the
//     deadline (and a search with one cut short proves nothing); CBC
//     checks the clock between its other steps, so one under way that is
//     no simplex iteration finishes first: the seed's O(N) passes
//     (lagrangian_assigner.h, warning 2),
//     the LP solver's presolve, a preprocessing pass, a cut generator.
//     Measured (docs/PERFORMANCE.md): at most 0.07 s over on 77,000
//     candidates, 0.9 s over 20 s on 293,000.
//  2. One search at a time per process: CBC's driver keeps its command
//     reader and printing switch in globals, so concurrent Solve() calls
//     queue for it, and the wait counts against their time limits.
//  3. "Least total error" is exact up to CBC's tolerances: the search ignores
//     improvements below 1e-9 of the largest candidate error, and its LPs
//     work to about 1e-7 of it; packings closer than that in total error may
//     come out in either order.
//  4. CBC prints nothing: its driver runs at log level 0 with every message
//     handler silenced, so the command line's JSON on stdout stays clean;
//     it installs no signal handler. Each Solve() builds its own CBC models.
//  5. The figure "nodes" counts the branch-and-bound nodes of both phases, summed
//     over the connected components of the candidates, which Solve() hands
//     to it one at a time (decomposable; assigner.h), each a smaller program.
#pragma once

#include <vector>

#include "foa/assigner.h"

namespace foa::plugins {

class ExactAssigner : public Assigner {
 public:
  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;
};

}  // namespace foa::plugins
