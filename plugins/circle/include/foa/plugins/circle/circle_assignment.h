// Circle assignment: the algorithm of paper 3.3 for 4n range sensors
// equally spaced on a circle and 2n targets inside it, on positions — the
// core circle-1.42 and its benchmark both run.
//
// The sensors fall into n groups of four a quarter turn apart, c1..c4
// counter-clockwise (slots g, g + n, g + 2n, g + 3n); pairing sensor i with
// sensor i + n, as the paper does, pairs (c1, c2) and (c3, c4) of every
// group. The targets are assigned arbitrarily — targets 2g and 2g + 1 to
// group g's (c1, c2) and (c3, c4) — and each group is then settled by the
// paper's defective-region swaps (ResolveGroup()).
//
// A target is defective for a pair when it sees the pair at more than
// 3 pi / 4: inside the lens A_ij between the chord's circle arc and its
// mirror image (Fig. 10). Inside the circle a pair 90 degrees apart is seen
// at no less than pi / 4, so outside the lens the error 1 / sin is at most
// 1 / sin(3 pi / 4) = sqrt 2 (Proposition 14); the four lenses of a group
// meet only at the sensors (Proposition 15), so each target lies in at most
// one, and one of four arrangements always leaves both targets good:
//   1. as assigned: t1 on (c1, c2), t2 on (c3, c4);
//   2. targets swapped: t1 on (c3, c4), t2 on (c1, c2);
//   3. pairs swapped: t1 on (c4, c1), t2 on (c2, c3);
//   4. pairs swapped the other way: t1 on (c2, c3), t2 on (c4, c1).
// ResolveGroup() takes the first arrangement that leaves both good — in
// general position exactly what the paper's three cases do (1 when nothing
// is defective; 2 for "t2 in A34" and "t2 good and outside A12"; 3 for
// "t2 good and inside A12", and for the mirrored cases met when the scan
// reaches t2 first). Arrangement 4 is for a target sitting on a sensor,
// which touches two lenses (3 would put it on that sensor). The paper's
// "c3 (resp. c4) is the antipodal of c1 (resp. c3)" should read "of c2".
//
//   std::string why;
//   std::optional<std::vector<foa::plugins::SensorTriple>> tracks =
//       foa::plugins::AssignOnCircle(sensor_positions, target_positions, &why);
//
// Guarantee (Theorem 16): every target's error is at most sqrt 2 < 1.42.
// Every pair's error is at least 1, so that is within sqrt 2 of the least
// error the target could have, hence within sqrt 2 of the optimum's sum and
// of its largest error at once — and of any placement of the sensors on the
// circle (3.4's universal placement). Exception: two targets of one group on
// the same sensor (no arrangement then spares both; the best is taken).
//
// Counts: with T < 2n targets the groups fill in order (a group with one
// target picks among its four pairs in the same order), the rest idle; with
// T > 2n the first 2n targets (by index) are tracked — any 2n keep the
// bound, the optimum spending at least 1 on each of its 2n.
//
// Warm start: the paper's experiment (3.3.1) keeps "the sensor pairs
// assigned to every two targets ... chosen from the initial four sensors
// assigned to the targets". Given the previous assignment, a target it
// placed on a quarter-turn pair stays in that pair's group, and the group's
// swaps start from the arrangement it was in (the first target's pair is
// "as assigned"), so a pair changes only when a target has entered its
// pair's defective region. The targets it leaves out take the free places,
// in index order, group by group (opposite a lone target, or as
// above in an empty group). Without a warm start this is the cold
// algorithm, and the guarantee holds either way: it is per group.
//
// Running time: O(N + T) — the fit (sensor_circle.h), the inside test, and
// O(1) per group.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/plugins/circle/sensor_circle.h"
#include "foa/plugins/geometric/sensor_triple.h"

namespace foa::plugins {

// sin(3 pi / 4) = 1 / sqrt 2: a target is good for a pair it sees with at
// least this sine — an error of at most sqrt 2.
inline constexpr double kGoodSine = 0.70710678118654752;

// The pairs of a group: pair p joins its sensors p and (p + 1) mod 4, so
// 0 = (c1, c2), 1 = (c2, c3), 2 = (c3, c4), 3 = (c4, c1).
struct GroupChoice {
  int first_pair = 0;    // the pair of the group's first target
  int second_pair = -1;  // the pair of its second target, -1 when it has one
};

// The paper's swap procedure on one group: `group` the positions of c1..c4,
// `second` null for a group with one target. The first of the four
// arrangements above under which every target sees its pair with sine
// >= kGoodSine; if none, the one with the largest least sine.
GroupChoice ResolveGroup(const std::array<Vec2, 4>& group, const Vec2& first, const Vec2* second);

// The whole algorithm, or nullopt with "circle-1.42 needs ..." in *why (the
// sensors fail FitSensorCircle, or a target lies more than tolerance *
// radius outside the circle). Triples index `sensors` and `targets`;
// `previous`, such triples too, is the warm start (header): a triple of an
// unknown sensor or target, off the quarter-turn pairs, of a target given
// already or crowding its group, is left out.
std::optional<std::vector<SensorTriple>> AssignOnCircle(std::span<const Vec2> sensors,
                                                        std::span<const Vec2> targets,
                                                        std::string* why,
                                                        std::span<const SensorTriple> previous = {},
                                                        double tolerance = kGeometryTolerance);

}  // namespace foa::plugins
