#include "foa/plugins/circle/circle_assignment.h"

#include <algorithm>

#include "foa/measurement_information.h"
#include "foa/plugins/geometric/precondition.h"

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

namespace {

// One group's targets, the first with the lower index (-1: no target), and
// the first's pair.
struct GroupTargets {
  std::array<int, 2> targets = {-1, -1};
  int pair = 0;

  int size() const { return (targets[0] >= 0) + (targets[1] >= 0); }
  // Target `target` on `pair`, opposite the one already here if any.
  void Add(int target, int target_pair) {
    if (targets[0] < 0) {
      targets[0] = target;
      pair = target_pair;
    } else if (target > targets[0]) {
      targets[1] = target;
    } else {
      targets[1] = targets[0];
      targets[0] = target;
      pair = target_pair;
    }
  }
};

// The groups of `previous`, sized for circle's groups: each triple on a
// quarter-turn pair places its target in that pair's group, on that pair.
// A triple off the circle's pairs, of a target placed already, or that
// would crowd its group (two targets share a group only on opposite pairs)
// is left out; its target is then placed as a new one.
std::vector<GroupTargets> GroupsOf(const SensorCircle& circle,
                                   std::span<const SensorTriple> previous, int num_targets,
                                   std::vector<bool>* placed) {
  const int groups = circle.num_sensors() / 4;
  std::vector<int> slot_of(circle.num_sensors());
  for (int s = 0; s < circle.num_sensors(); ++s) slot_of[circle.slots[s].sensor] = s;
  std::vector<GroupTargets> result(groups);
  const auto valid_sensor = [&circle](int sensor) {
    return sensor >= 0 && sensor < circle.num_sensors();
  };
  for (const SensorTriple& triple : previous) {
    if (!valid_sensor(triple.sensor_a) || !valid_sensor(triple.sensor_b) || triple.target < 0 ||
        triple.target >= num_targets || (*placed)[triple.target]) {
      continue;
    }
    const int a = slot_of[triple.sensor_a];
    const int b = slot_of[triple.sensor_b];
    if (a % groups != b % groups) continue;
    // Slot s is corner s / groups of group s % groups; pair p joins corners
    // p and p + 1 (mod 4).
    const int corner_a = a / groups;
    const int corner_b = b / groups;
    int pair = -1;
    if ((corner_b - corner_a + 4) % 4 == 1) pair = corner_a;
    if ((corner_a - corner_b + 4) % 4 == 1) pair = corner_b;
    GroupTargets& group = result[a % groups];
    if (pair < 0 || group.size() == 2 || (group.size() == 1 && (pair - group.pair + 4) % 4 != 2)) {
      continue;
    }
    group.Add(triple.target, pair);
    (*placed)[triple.target] = true;
  }
  return result;
}

}  // namespace

std::optional<std::vector<SensorTriple>> AssignOnCircle(std::span<const Vec2> sensors,
                                                        std::span<const Vec2> targets,
                                                        std::string* why,
                                                        std::span<const SensorTriple> previous,
                                                        double tolerance) {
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

  // The warm start's groups, then the other targets, in index order, into
  // the free places group by group: opposite a lone target, or on pairs 0
  // and 2 of an empty group (the paper's arbitrary assignment).
  const int num_targets = static_cast<int>(targets.size());
  std::vector<bool> placed(num_targets, false);
  std::vector<GroupTargets> groups = GroupsOf(*circle, previous, num_targets, &placed);
  int next = 0;
  const auto next_new = [&] {
    while (next < num_targets && placed[next]) ++next;
    return next < num_targets ? next++ : -1;
  };
  for (GroupTargets& group : groups) {
    while (group.size() < 2) {
      const int target = next_new();
      if (target < 0) break;
      group.Add(target, group.size() == 0 ? 0 : (group.pair + 2) % 4);
    }
  }

  const int quarter = circle->num_sensors() / 4;
  std::vector<SensorTriple> triples;
  for (int g = 0; g < quarter; ++g) {
    const GroupTargets& group = groups[g];
    if (group.size() == 0) continue;
    // The group rotated to start at the first target's pair, so that
    // ResolveGroup()'s "as assigned" is the arrangement it is in.
    std::array<int, 4> ids;
    std::array<Vec2, 4> rotated;
    for (int c = 0; c < 4; ++c) {
      const SensorCircle::Slot& slot = circle->slots[g + ((group.pair + c) % 4) * quarter];
      ids[c] = slot.sensor;
      rotated[c] = slot.position;
    }
    const int first = group.targets[0];
    const int second = group.targets[1];
    const GroupChoice choice =
        ResolveGroup(rotated, targets[first], second >= 0 ? &targets[second] : nullptr);
    triples.push_back({ids[choice.first_pair], ids[(choice.first_pair + 1) % 4], first});
    if (second >= 0) {
      triples.push_back({ids[choice.second_pair], ids[(choice.second_pair + 1) % 4], second});
    }
  }
  return triples;
}

}  // namespace foa::plugins
