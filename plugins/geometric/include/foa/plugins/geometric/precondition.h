// Preconditions of the geometric assigners: the pieces their
// kPreconditionFailed messages are made of.
//
// A geometric assigner states what geometry it needs (collinear cameras,
// equidistant cameras, range sensors equally spaced on a circle, targets
// inside it). An instance without it is an outcome, not an exception
// (STYLE.md §5): status kPreconditionFailed and a message that names the
// requirement, the offending sensor or target and by how much, e.g.
//
//   line-2approx needs collinear cameras: sensor 7 is 0.31 m off the line
//   through sensors 0 and 9 (tolerance 1e-6 of the extent)
//
//   if (std::optional<std::string> why = foa::plugins::CheckSensorKinds(
//           scene, foa::SensorKind::kBearing, "line-2approx")) {
//     return foa::plugins::FailPrecondition(std::move(*why), result);
//   }
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foa/assigner.h"
#include "foa/scene.h"
#include "foa/sensor.h"

namespace foa::plugins {

// The relative tolerance every geometric precondition uses by default: a
// sensor may be this fraction of the configuration's size (the cameras'
// extent, the circle's radius) away from where the geometry puts it.
inline constexpr double kGeometryTolerance = 1e-6;

// Sets result's status to kPreconditionFailed with `message`; returns no
// tracks, so that Assign() can end with `return FailPrecondition(...)`.
std::vector<int> FailPrecondition(std::string message, AssignmentResult* result);

// `value` with three significant digits and a short exponent: 0.31, 1e-6,
// 2.5e+3. For messages.
std::string ShortNumber(double value);

// nullopt when every sensor of the scene is of `kind`; otherwise
// "<assigner> needs <bearing|range> sensors: sensor 3 is a range sensor".
std::optional<std::string> CheckSensorKinds(const Scene& scene, SensorKind kind,
                                            std::string_view assigner);

}  // namespace foa::plugins
