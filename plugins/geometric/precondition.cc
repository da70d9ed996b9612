#include "foa/plugins/geometric/precondition.h"

#include <cstdio>

namespace foa::plugins {

std::vector<int> FailPrecondition(std::string message, AssignmentResult* result) {
  result->status = SolveStatus::kPreconditionFailed;
  result->message = std::move(message);
  return {};
}

std::string ShortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", value);
  std::string number = text;
  // printf's exponent has at least two digits: "1e-06" reads better as "1e-6".
  const std::size_t e = number.find('e');
  if (e != std::string::npos && e + 2 < number.size() && number[e + 2] == '0') {
    number.erase(e + 2, 1);
  }
  return number;
}

std::optional<std::string> CheckSensorKinds(const Scene& scene, SensorKind kind,
                                            std::string_view assigner) {
  for (int sensor = 0; sensor < scene.num_sensors(); ++sensor) {
    const SensorKind found = scene.sensors[sensor].kind;
    if (found != kind) {
      return std::string(assigner) + " needs " + SensorKindName(kind) + " sensors: sensor " +
             std::to_string(sensor) + " is a " + SensorKindName(found) + " sensor";
    }
  }
  return std::nullopt;
}

}  // namespace foa::plugins
