// Picking the measurements a filter fuses, and warning about the others.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "foa/filters/filter.h"
#include "foa/filters/measurement.h"
#include "foa/logger.h"

namespace foa::filters::internal {

// The measurements that are usable (Measurement::IsUsable) and that
// `accept(measurement, &why)` also takes. Each other one is logged as a
// warning naming `filter` and its index, and counted in report->num_rejected;
// report->num_fused is the number kept.
template <typename Accept>
std::vector<Measurement> SelectMeasurements(std::span<const Measurement> measurements,
                                            const char* filter, const Accept& accept,
                                            UpdateReport* report) {
  std::vector<Measurement> kept;
  kept.reserve(measurements.size());
  for (std::size_t i = 0; i < measurements.size(); ++i) {
    std::string why;
    if (measurements[i].IsUsable(&why) && accept(measurements[i], &why)) {
      kept.push_back(measurements[i]);
    } else {
      logger()->warn("{}: {} measurement {} rejected: {}", filter,
                     MeasurementKindName(measurements[i].kind), i, why);
      ++report->num_rejected;
    }
  }
  report->num_fused = static_cast<int>(kept.size());
  return kept;
}

// Accepts every usable measurement.
inline bool AcceptAll(const Measurement& /*measurement*/, std::string* /*why*/) { return true; }

}  // namespace foa::filters::internal
