#include "foa/sensor.h"

#include <cmath>

namespace foa {
namespace {

bool Fail(std::string* why, const std::string& message) {
  if (why != nullptr) *why = message;
  return false;
}

}  // namespace

const char* SensorKindName(SensorKind kind) {
  return kind == SensorKind::kBearing ? "bearing" : "range";
}

Sensor Sensor::Bearing(const Vec2& position) {
  Sensor sensor;
  sensor.kind = SensorKind::kBearing;
  sensor.position = position;
  sensor.sigma = kDefaultBearingSigma;
  return sensor;
}

Sensor Sensor::Range(const Vec2& position) {
  Sensor sensor;
  sensor.kind = SensorKind::kRange;
  sensor.position = position;
  sensor.sigma = kDefaultRangeSigma;
  return sensor;
}

bool Sensor::IsValid(std::string* why) const {
  if (!position.allFinite()) return Fail(why, "position: must be finite");
  if (!std::isfinite(heading)) return Fail(why, "heading: must be finite");
  if (!(field_of_view > 0) || std::isinf(field_of_view)) {
    return Fail(why, "field_of_view: must be a finite angle > 0 rad");
  }
  if (!(max_range > 0)) return Fail(why, "max_range: must be > 0");
  if (!(sigma > 0) || std::isinf(sigma)) return Fail(why, "sigma: must be finite and > 0");
  return true;
}

}  // namespace foa
