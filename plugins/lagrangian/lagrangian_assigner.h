// LagrangianAssigner: near-optimal assignments for any sensor placement,
// each with a proof of how near — the paper's open problem (3.5, 4:
// "minimizing the tracking error under general sensor placement").
//
// Primal-dual: sensor prices y (assignment_bound.h) are improved by
// supergradient steps; each bound they prove is a certificate, and each is
// also turned into an answer:
//   1. start: greedy (least error first) or the warm start, then the count
//      searches (2-local, AugmentByChains) and the error searches
//      (DescendError, DescendByChains; error_descent.h, ejection_chains.h);
//   2. count: steps on U(y), the upper bound on the tracks; every few steps
//      the prices guide a packing — every target, cheapest reduced cost
//      first, takes its cheapest free candidate — which the same searches
//      repair and polish; the best answer so far is kept;
//   3. error (kMinError): the same with L_n(y), the lower bound on the total
//      error of any packing with at least n tracks, n the answer's count; an
//      answer with more tracks restarts the steps at its count.
// It stops at options.gap (stats.gap, assigner.h), options.max_iterations
// steps, when the steps stall, or at the time limit.
//
//   foa::plugins::LagrangianAssigner lagrangian({.gap = 1e-3});
//   foa::AssignmentResult result =
//       lagrangian.Solve({.candidates = candidates, .objective = foa::Objective::kMinError});
//   // result.stats.lower_bound <= the least total error of any packing with
//   // result.num_tracks tracks; result.stats.gap, result.certificate.
//
// Guarantee: none a priori — min-error FOA is inapproximable (paper 3.1) and
// 3-set packing NP-hard (3.5) — but every answer carries its proven gap, and
// the count is at least 2-local's (within 2 of the most tracks). The bound
// is the LP relaxation's at best. Running time: O(N) per step, O(N) per
// guided packing plus 2-local's passes and DescendError's.
//
// Warnings:
//  1. Decomposable: Solve() runs it per connected component; the gap and
//     the bounds are of the whole answer.
//  2. Deterministic for a given problem; the time limit stops the steps and
//     the searches (status kTimeLimitReached), never below the greedy start
//     and with O(N) work past the deadline: the 2-local pass and the
//     DescendError pass of the packing at hand, and Solve()'s check of the
//     certificate.
#pragma once

#include <string>
#include <vector>

#include "foa/assigner.h"

namespace foa::plugins {

class LagrangianAssigner final : public Assigner {
 public:
  struct Options {
    // Stop once stats.gap is at most this, in [0, 1).
    double gap = 1e-3;
    // At most this many price steps of each kind, >= 0.
    int max_iterations = 2000;

    bool IsValid(std::string* why) const;
  };

  LagrangianAssigner() = default;
  explicit LagrangianAssigner(Options options) : options_(options) {}

  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;

 private:
  Options options_;
};

}  // namespace foa::plugins
