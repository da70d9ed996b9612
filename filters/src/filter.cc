#include "foa/filters/filter.h"

#include <cstdio>

namespace foa::filters {

std::string UpdateReport::BriefReport() const {
  std::string line =
      "fused " + std::to_string(num_fused) + ", rejected " + std::to_string(num_rejected);
  if (effective_sample_size) {
    char ess[32];
    std::snprintf(ess, sizeof ess, ", ESS %.1f", *effective_sample_size);
    line += ess;
  }
  if (resampled) line += ", resampled";
  if (weight_collapse) line += ", weight collapse recovered";
  return line;
}

}  // namespace foa::filters
