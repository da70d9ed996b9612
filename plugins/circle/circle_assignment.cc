#include "circle/circle_assignment.h"

#include <algorithm>

#include "foa/measurement_information.h"
#include "geometric/precondition.h"

namespace foa::plugins {
namespace {

struct Arrangement {
  int first_pair;
  int second_pair;
};

// In the order ResolveGroup() tries them (see the header).
constexpr std::array<Arrangement, 4> kArrangements = {{{0, 2}, {2, 0}, {3, 1}, {1, 3}}};

double SineOfPair(const std::array<Vec2, 4>& group, int pair, const Vec2& target) {
  return SineOfAngle(group[pair], target, group[(pair + 1) % 4]);
}

}  // namespace

GroupChoice ResolveGroup(const std::array<Vec2, 4>& group, const Vec2& first, const Vec2* second) {
  int best = 0;
  double best_sine = -1.0;
  for (int a = 0; a < static_cast<int>(kArrangements.size()); ++a) {
    const Arrangement& arrangement = kArrangements[a];
    double sine = SineOfPair(group, arrangement.first_pair, first);
    if (second != nullptr) {
      sine = std::min(sine, SineOfPair(group, arrangement.second_pair, *second));
    }
    if (sine >= kGoodSine) {
      best = a;
      break;
    }
    if (sine > best_sine) {
      best_sine = sine;
      best = a;
    }
  }
  return {kArrangements[best].first_pair, second != nullptr ? kArrangements[best].second_pair : -1};
}

std::optional<std::vector<SensorTriple>> AssignOnCircle(std::span<const Vec2> sensors,
                                                        std::span<const Vec2> targets,
                                                        std::string* why, double tolerance) {
  std::optional<SensorCircle> circle = FitSensorCircle(sensors, why, tolerance);
  if (!circle) return std::nullopt;
  const double reach = circle->radius * (1.0 + tolerance);
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const double distance = (targets[t] - circle->centre).norm();
    if (distance > reach) {
      *why = "circle-1.42 needs the targets inside the circle: target " + std::to_string(t) +
             " is " + ShortNumber(distance - circle->radius) + " m outside (radius " +
             ShortNumber(circle->radius) + " m, tolerance " + ShortNumber(tolerance) +
             " of the radius)";
      return std::nullopt;
    }
  }

  const int groups = circle->num_sensors() / 4;
  const int tracked = std::min<int>(static_cast<int>(targets.size()), 2 * groups);
  std::vector<SensorTriple> triples;
  triples.reserve(tracked);
  for (int g = 0; 2 * g < tracked; ++g) {
    std::array<int, 4> ids;
    std::array<Vec2, 4> group;
    for (int c = 0; c < 4; ++c) {
      const SensorCircle::Slot& slot = circle->slots[g + c * groups];
      ids[c] = slot.sensor;
      group[c] = slot.position;
    }
    const int first = 2 * g;
    const int second = first + 1 < tracked ? first + 1 : -1;
    const GroupChoice choice =
        ResolveGroup(group, targets[first], second >= 0 ? &targets[second] : nullptr);
    triples.push_back({ids[choice.first_pair], ids[(choice.first_pair + 1) % 4], first});
    if (second >= 0) {
      triples.push_back({ids[choice.second_pair], ids[(choice.second_pair + 1) % 4], second});
    }
  }
  return triples;
}

}  // namespace foa::plugins
