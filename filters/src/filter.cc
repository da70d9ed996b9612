#include "foa/filters/filter.h"

#include <cstdio>

#include "internal/linear_algebra.h"

namespace foa::filters {

bool ControlInput::IsValid(std::string* why) const {
  const auto fail = [why](const char* message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (!value.allFinite()) return fail("control value: must be finite");
  if (!internal::IsSymmetricPsd(covariance)) {
    return fail("control covariance: must be finite, symmetric and PSD");
  }
  return true;
}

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
