// The paper's Table 4 loop, written the direct way, for comparison with
// foa's 2-local assigner in the benchmarks.
//
// For each track a of the solution, scan all N candidates for the ones that
// conflict with the solution only through a (owner arrays make each test
// O(1)), then try every pair of them: O(|S| N + sum of squared list sizes)
// per pass, the O(N^2) the paper quotes. foa's TwoLocalAssigner finds the
// same kind of swap in O(N) per pass.
#pragma once

#include <array>
#include <vector>

#include "foa/candidate_set.h"

namespace foa::bench {

struct NaiveTwoLocalResult {
  std::vector<int> track_ids;
  long long improving_swaps = 0;
};

// Starts from `initial` (a packing, e.g. greedy's) and swaps until no track
// can be replaced by two; then the packing is also made maximal.
NaiveTwoLocalResult NaiveTwoLocal(const CandidateSet& candidates, std::vector<int> initial);

}  // namespace foa::bench
