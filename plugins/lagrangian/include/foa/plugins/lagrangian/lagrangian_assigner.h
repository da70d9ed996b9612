// LagrangianAssigner: near-optimal assignments for any sensor placement,
// each with a proof of how near — the paper's open problem (3.5, 4:
// "minimizing the tracking error under general sensor placement").
//
// Primal-dual: sensor prices y (assignment_bound.h) prove the bounds, and
// guide the packings that are the answers:
//   1. start: greedy (least error first) or the warm start, then the count
//      searches (2-local, AugmentByChains) and the error searches
//      (DescendError, DescendByChains; error_descent.h, ejection_chains.h);
//   2. the LP relaxation, solved exactly by column generation with Clp
//      (lp_prices.h): its duals are the best prices any certificate has
//      (the bounds equal the LP optima), and its optimum, at the most tracks
//      the LP allows, is rounded from its support (by descending x_t) and,
//      unless that is within options.gap, by LP diving, the targets left
//      over guided by its reduced costs, then repaired and polished by the
//      searches; the count bound comes from the same solve's duals;
//   3. the fallback where the LP gave no optimal prices (Clp failed, or it
//      ran out of its half of the time limit): supergradient steps on U(y),
//      the upper bound on the tracks, and (kMinError) on L_n(y), the lower
//      bound on the total error of any packing with at least n tracks, n
//      the answer's count; every few steps the prices guide a packing —
//      every target, cheapest reduced cost first, takes its cheapest free
//      candidate — which the same searches repair and polish; an answer
//      with more tracks restarts the error steps at its count.
// The best answer so far is kept. Steps stop at options.gap (stats.gap,
// assigner.h), options.max_iterations steps, when they stall, or at the
// time limit.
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
// is the LP relaxation's at best, and is that whenever the LP solves.
// Running time: the LP's simplex iterations dominate (docs/PERFORMANCE.md:
// 0.05 s at 100 targets and 19,000 candidates, seconds at 1,000); each
// pricing pass, price step and guided packing is O(N), plus 2-local's passes
// and the chain searches.
//
// Warnings:
//  1. Decomposable: Solve() runs it per connected component; the gap and
//     the bounds are of the whole answer.
//  2. Deterministic for a given problem (Clp's simplex is); the time limit
//     stops the LP, the steps and the searches (status kTimeLimitReached),
//     never below the greedy start and with O(N) work past the deadline:
//     the 2-local pass and the DescendError pass of the packing at hand,
//     and Solve()'s check of the certificate. Under a time limit the LP may
//     stop first and leave weaker, still valid, prices.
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
