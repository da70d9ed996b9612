// MaxWeightPerfectMatching: a maximum-weight perfect matching of a complete
// graph, through LEMON's MaxWeightedPerfectMatching (Edmonds' blossom
// algorithm with a dual solution, O(n m log n) = O(n^3 log n) on n nodes).
//
//   // Four nodes, weights row-major: w[i * 4 + j] for the edge {i, j}.
//   std::vector<double> w = {0, 1, 2, 6,  1, 0, 5, 3,  2, 5, 0, 4,  6, 3, 4, 0};
//   std::vector<int> mate = foa::plugins::MaxWeightPerfectMatching(4, w);
//   // {0-3, 1-2}: 6 + 5 = 11 beats 1 + 4 and 2 + 3; mate = {3, 2, 1, 0}.
//
// Plain std::vector on purpose: this header is compiled both as C++17 (with
// LEMON, whose headers do not build as C++20) and as C++20 (by its callers).
//
// Warnings:
//  1. num_nodes must be even (a perfect matching exists on a complete graph
//     exactly then); weights must hold num_nodes^2 finite values and be
//     symmetric. The diagonal is ignored. Checked: std::invalid_argument.
//  2. Among matchings of equal weight LEMON returns one of its choosing:
//     callers must not rely on which.
#pragma once

#include <vector>

namespace foa::plugins {

// mate[i] is the node matched to node i.
std::vector<int> MaxWeightPerfectMatching(int num_nodes, const std::vector<double>& weights);

}  // namespace foa::plugins
