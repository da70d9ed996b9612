#include "foa/plugins/circle/sensor_circle.h"

#include <algorithm>
#include <cmath>

namespace foa::plugins {
namespace {

// "(x, y)". Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on
// "(" + std::string.
std::string Point(const Vec2& p) {
  std::string text = "(";
  text += ShortNumber(p.x());
  text += ", ";
  text += ShortNumber(p.y());
  text += ")";
  return text;
}

}  // namespace

std::optional<SensorCircle> FitSensorCircle(std::span<const Vec2> sensors, std::string* why,
                                            double tolerance) {
  const int n = static_cast<int>(sensors.size());
  const std::string tolerance_text = "tolerance " + ShortNumber(tolerance) + " of the radius";
  if (n < 4 || n % 4 != 0) {
    // Leaving spare sensors out cannot help: an equally spaced subset of n
    // equally spaced points has n / d of them for a divisor d of n, which is
    // a multiple of 4 only when n is.
    *why = "circle-1.42 needs 4n range sensors, n >= 1, for sensors a quarter turn apart; got " +
           std::to_string(n) + (n >= 4 ? ", and no equally spaced subset of them has 4n sensors"
                                       : "");
    return std::nullopt;
  }
  SensorCircle circle;
  for (const Vec2& p : sensors) circle.centre += p;
  circle.centre /= n;
  for (const Vec2& p : sensors) circle.radius += (p - circle.centre).norm();
  circle.radius /= n;
  if (!(circle.radius > 0)) {
    *why = "circle-1.42 needs the sensors on a circle: all are at " + Point(circle.centre);
    return std::nullopt;
  }

  int worst = 0;
  double worst_offset = 0.0;
  for (int s = 0; s < n; ++s) {
    const double offset = std::abs((sensors[s] - circle.centre).norm() - circle.radius);
    if (offset > worst_offset) {
      worst_offset = offset;
      worst = s;
    }
  }
  if (worst_offset > tolerance * circle.radius) {
    *why = "circle-1.42 needs the sensors on a circle: sensor " + std::to_string(worst) + " is " +
           ShortNumber(worst_offset) + " m off the circle of radius " + ShortNumber(circle.radius) +
           " m about their centroid " + Point(circle.centre) + " (" + tolerance_text + ")";
    return std::nullopt;
  }

  // Each sensor's slot from its angle counter-clockwise from sensor 0. The
  // angular tolerance is capped at a quarter of the spacing so that a sensor
  // accepted within it has one slot only.
  const double spacing = kTwoPi / n;
  const double angle_tolerance = std::min(tolerance, 0.25 * spacing);
  const Vec2 zero = sensors[0] - circle.centre;
  const double angle_zero = std::atan2(zero.y(), zero.x());
  circle.slots.assign(n, {});
  for (int s = 0; s < n; ++s) {
    const Vec2 r = sensors[s] - circle.centre;
    // Both angles are in [-pi, pi], so one turn added makes the difference
    // an angle in [0, 2 pi].
    double angle = std::atan2(r.y(), r.x()) - angle_zero;
    if (angle < 0) angle += kTwoPi;
    const double slot = std::floor(angle / spacing + 0.5);
    const double deviation = std::abs(angle - slot * spacing);
    if (deviation > angle_tolerance) {
      *why = "circle-1.42 needs equally spaced sensors: sensor " + std::to_string(s) + " is " +
             ShortNumber(deviation * 180 / kPi) + " degrees (" +
             ShortNumber(deviation * circle.radius) + " m) from its equally spaced position, " +
             ShortNumber(slot * spacing * 180 / kPi) + " degrees from sensor 0 (" +
             (angle_tolerance == tolerance
                  ? tolerance_text
                  : "tolerance a quarter of the spacing, " +
                        ShortNumber(angle_tolerance * 180 / kPi) + " degrees") +
             ")";
      return std::nullopt;
    }
    // Written blind (no read of the slot first: with the sensors in random
    // order that read would miss the cache every time); two sensors in one
    // slot leave another empty, found below.
    circle.slots[static_cast<int>(slot) == n ? 0 : static_cast<int>(slot)] = {sensors[s], s};
  }
  const auto empty = std::find_if(circle.slots.begin(), circle.slots.end(),
                                  [](const SensorCircle::Slot& slot) { return slot.sensor < 0; });
  if (empty != circle.slots.end()) {
    const int index = static_cast<int>(empty - circle.slots.begin());
    *why = "circle-1.42 needs equally spaced sensors: no sensor is at the position " +
           ShortNumber(index * spacing * 180 / kPi) +
           " degrees from sensor 0, and two share another";
    return std::nullopt;
  }
  return circle;
}

}  // namespace foa::plugins
