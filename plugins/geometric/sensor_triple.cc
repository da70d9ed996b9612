#include "foa/plugins/geometric/sensor_triple.h"

namespace foa::plugins {

std::vector<int> CandidateIdsOf(const CandidateSet& candidates,
                                std::span<const SensorTriple> triples) {
  std::vector<int> ids;
  ids.reserve(triples.size());
  for (const SensorTriple& triple : triples) {
    const int id = candidates.Find(triple.sensor_a, triple.sensor_b, triple.target);
    if (id >= 0) ids.push_back(id);
  }
  return ids;
}

}  // namespace foa::plugins
