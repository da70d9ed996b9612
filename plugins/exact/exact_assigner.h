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
//   1. maximise sum x_t: a pure integer objective, so CBC prunes by whole
//      tracks; its optimum is the largest count, count*;
//   2. add the row sum x_t = count* and minimise sum error_t x_t.
//
// Use it on small instances (a few dozen targets, a few hundred candidates)
// and as the oracle the tests hold the other assigners to. For large steps
// use "greedy" or "2-local", or give a time limit.
//
//   foa::plugins::ExactAssigner exact;
//   foa::AssignmentResult result = exact.Solve({.candidates = candidates});
//   // result.stats.proven_optimal == true: no packing has more tracks, and
//   // none with as many tracks has less total error.
//
// Guarantee and running time: exact (ratio 1 for both objectives) whenever
// stats.proven_optimal is true. Maximum 3-set packing is NP-hard (paper 3.5;
// Garey and Johnson: set packing stays NP-complete with sets of size 3), so
// the worst case is exponential in the number of candidates; each
// branch-and-bound node costs an LP solve. Meant for instances of tens of
// targets and as the tests' oracle; on larger ones give a time limit and
// read stats.proven_optimal.
//
// Warnings:
//  1. Time limit: problem.time_limit_seconds is shared by both phases (phase 2
//     gets what phase 1 left). When it runs out the answer is the best packing
//     found, status kTimeLimitReached, stats.proven_optimal false — and still
//     at least as many tracks as a greedy packing (or the warm start), which
//     seeds CBC.
//  2. "Least total error" is exact up to CBC's tolerances: the search ignores
//     improvements below 1e-9 of the largest candidate error, and its LPs
//     work to about 1e-7 of it; packings closer than that in total error may
//     come out in either order.
//  3. CBC prints nothing: every log level is set to 0, so the command line's
//     JSON on stdout stays clean. Each Solve() builds its own CBC model.
//  4. stats.nodes counts the branch-and-bound nodes of both phases.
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
