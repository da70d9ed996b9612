// Compiled as C++17: see CMakeLists.txt.
#include "match_assign/lemon_matching.h"

#include <lemon/full_graph.h>
#include <lemon/matching.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace foa::plugins {

std::vector<int> MaxWeightPerfectMatching(int num_nodes, const std::vector<double>& weights) {
  if (num_nodes < 0 || num_nodes % 2 != 0) {
    throw std::invalid_argument("a perfect matching needs an even number of nodes, got " +
                                std::to_string(num_nodes));
  }
  const std::size_t n = static_cast<std::size_t>(num_nodes);
  if (weights.size() != n * n) {
    throw std::invalid_argument("expected " + std::to_string(n * n) + " weights, got " +
                                std::to_string(weights.size()));
  }
  using Graph = lemon::FullGraph;
  Graph graph(num_nodes);
  Graph::EdgeMap<double> weight(graph);
  for (Graph::EdgeIt edge(graph); edge != lemon::INVALID; ++edge) {
    const std::size_t u = static_cast<std::size_t>(graph.id(graph.u(edge)));
    const std::size_t v = static_cast<std::size_t>(graph.id(graph.v(edge)));
    if (!std::isfinite(weights[u * n + v]) || weights[u * n + v] != weights[v * n + u]) {
      throw std::invalid_argument("the weight of edge " + std::to_string(u) + "-" +
                                  std::to_string(v) + " is not finite and symmetric");
    }
    weight[edge] = weights[u * n + v];
  }
  lemon::MaxWeightedPerfectMatching<Graph, Graph::EdgeMap<double>> matching(graph, weight);
  if (!matching.run()) throw std::invalid_argument("no perfect matching");
  std::vector<int> mate(n);
  for (Graph::NodeIt node(graph); node != lemon::INVALID; ++node) {
    mate[static_cast<std::size_t>(graph.id(node))] = graph.id(matching.mate(node));
  }
  return mate;
}

}  // namespace foa::plugins
