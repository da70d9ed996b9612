#include "foa/occluder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "foa/testing/random_instances.h"

namespace foa {
namespace {

using ::foa::testing::Uniform01;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// BlocksSight in both directions: the open segment has no direction, so the
// answer must not depend on which end is the sensor.
bool Blocked(const Occluder& occluder, const Vec2& eye, const Vec2& target) {
  const bool forward = BlocksSight(occluder, eye, target);
  EXPECT_EQ(forward, BlocksSight(occluder, target, eye))
      << "asymmetric for (" << eye.transpose() << ") -> (" << target.transpose() << ")";
  return forward;
}

// ---------------------------------------------------------------------------
// Segments. The wall runs from (0, 0) to (4, 0).

const Occluder kWall = Segment{{0, 0}, {4, 0}};

TEST(SegmentTest, CrossingBlocks) {
  EXPECT_TRUE(Blocked(kWall, {2, -1}, {2, 1}));
  EXPECT_TRUE(Blocked(kWall, {-1, -1}, {5, 1}));  // crosses at (2, 0)
}

TEST(SegmentTest, PassingBesideDoesNotBlock) {
  EXPECT_FALSE(Blocked(kWall, {5, -1}, {5, 1}));   // beyond the end (4, 0)
  EXPECT_FALSE(Blocked(kWall, {2, 1}, {2, 3}));    // on one side
  EXPECT_FALSE(Blocked(kWall, {2, -3}, {2, -1}));  // on the other side
}

TEST(SegmentTest, ParallelDoesNotBlock) {
  EXPECT_FALSE(Blocked(kWall, {0, 1}, {4, 1}));
  EXPECT_FALSE(Blocked(kWall, {-5, -2}, {9, -2}));
}

TEST(SegmentTest, CollinearOverlapBlocks) {
  EXPECT_TRUE(Blocked(kWall, {-1, 0}, {2, 0}));  // overlap [0, 2]
  EXPECT_TRUE(Blocked(kWall, {1, 0}, {3, 0}));   // the sight line inside the wall
  EXPECT_TRUE(Blocked(kWall, {-1, 0}, {5, 0}));  // the wall inside the sight line
  EXPECT_TRUE(Blocked(kWall, {0, 0}, {4, 0}));   // the same segment
}

TEST(SegmentTest, CollinearTouchingOnlyAtAnEndPointDoesNotBlock) {
  // The shared point is an end point of the line of sight, which is excluded.
  EXPECT_FALSE(Blocked(kWall, {4, 0}, {6, 0}));
  EXPECT_FALSE(Blocked(kWall, {-2, 0}, {0, 0}));
  // Collinear and disjoint.
  EXPECT_FALSE(Blocked(kWall, {5, 0}, {7, 0}));
  EXPECT_FALSE(Blocked(kWall, {-3, 0}, {-1, 0}));
}

TEST(SegmentTest, WallEndPointInsideTheSightLineBlocks) {
  // A T junction: the wall's end (4, 0) lies on the open line of sight.
  EXPECT_TRUE(Blocked(kWall, {4, -1}, {4, 1}));
  EXPECT_TRUE(Blocked(kWall, {-1, 1}, {1, -1}));  // through (0, 0)
}

TEST(SegmentTest, TouchingAtTheSightLinesEndPointsDoesNotBlock) {
  // A target on the wall is seen from either side.
  EXPECT_FALSE(Blocked(kWall, {2, -1}, {2, 0}));
  EXPECT_FALSE(Blocked(kWall, {-3, 2}, {1, 0}));
  EXPECT_FALSE(Blocked(kWall, {7, 3}, {4, 0}));  // the target at the wall's end
  // A wall that is a single point, at the sensor.
  const Occluder post = Segment{{0, 0}, {0, 0}};
  EXPECT_FALSE(Blocked(post, {0, 0}, {1, 1}));
}

TEST(SegmentTest, SensorOnTheWallSeesAwayFromIt) {
  EXPECT_FALSE(BlocksSight(kWall, {2, 0}, {2, 5}));
  EXPECT_FALSE(BlocksSight(kWall, {2, 0}, {-3, -1}));
  EXPECT_FALSE(BlocksSight(kWall, {0, 0}, {-1, 1}));  // mounted on the wall's end
}

TEST(SegmentTest, SensorOnTheWallLookingAlongItIsBlocked) {
  // From (2, 0) toward (6, 0) the open segment runs over (2, 4] of the wall.
  EXPECT_TRUE(BlocksSight(kWall, {2, 0}, {6, 0}));
  EXPECT_TRUE(BlocksSight(kWall, {2, 0}, {-1, 0}));
  EXPECT_TRUE(BlocksSight(kWall, {0, 0}, {1, 0}));
  // From the wall's end, looking along its line but away from it.
  EXPECT_FALSE(BlocksSight(kWall, {4, 0}, {9, 0}));
}

TEST(SegmentTest, PointWall) {
  const Occluder post = Segment{{2, 0}, {2, 0}};
  EXPECT_TRUE(Blocked(post, {0, 0}, {4, 0}));
  EXPECT_TRUE(Blocked(post, {1, -1}, {3, 1}));
  EXPECT_FALSE(Blocked(post, {0, 0}, {2, 0}));  // the post at the target
  EXPECT_FALSE(Blocked(post, {0, 1}, {4, 1}));
  EXPECT_FALSE(Blocked(post, {3, 0}, {4, 0}));
}

TEST(SegmentTest, EmptyLineOfSightMeetsNothing) {
  EXPECT_FALSE(BlocksSight(kWall, {2, 0}, {2, 0}));
  EXPECT_FALSE(BlocksSight(kWall, {2, 1}, {2, 1}));
}

// ---------------------------------------------------------------------------
// Polygons.

Polygon Square(bool clockwise) {
  Polygon square{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}};
  if (clockwise) std::reverse(square.vertices.begin(), square.vertices.end());
  return square;
}

class SquareTest : public ::testing::TestWithParam<bool> {
 protected:
  const Occluder square_ = Square(GetParam());
};

TEST_P(SquareTest, CrossingBlocks) {
  EXPECT_TRUE(Blocked(square_, {-1, 2}, {5, 2}));
  EXPECT_TRUE(Blocked(square_, {-1, -1}, {5, 5}));  // along the diagonal
}

TEST_P(SquareTest, PassingBesideDoesNotBlock) {
  EXPECT_FALSE(Blocked(square_, {-1, 5}, {5, 5}));
  EXPECT_FALSE(Blocked(square_, {5, -1}, {5, 5}));
  // The line y = x + 5 misses the corner (0, 4) by |0 - 4 + 5| / sqrt(2).
  EXPECT_FALSE(Blocked(square_, {-1, 4}, {3, 8}));
}

TEST_P(SquareTest, SightLineWhollyInsideBlocks) {
  EXPECT_TRUE(Blocked(square_, {1, 1}, {3, 3}));
  EXPECT_TRUE(Blocked(square_, {1, 2}, {1.5, 2}));
}

TEST_P(SquareTest, TargetInsideIsHidden) {
  EXPECT_TRUE(Blocked(square_, {-1, 2}, {2, 2}));
  EXPECT_TRUE(Blocked(square_, {10, 10}, {3.9, 3.9}));
}

TEST_P(SquareTest, SensorOnTheBoundary) {
  EXPECT_FALSE(BlocksSight(square_, {0, 2}, {-3, 2}));   // looking out
  EXPECT_FALSE(BlocksSight(square_, {0, 2}, {-3, 5}));   // looking out, obliquely
  EXPECT_TRUE(BlocksSight(square_, {0, 2}, {2, 2}));     // looking in
  EXPECT_TRUE(BlocksSight(square_, {0, 2}, {0, 6}));     // along the edge (0, 2)-(0, 4)
  EXPECT_FALSE(BlocksSight(square_, {0, 0}, {-1, -1}));  // at a vertex, looking out
  EXPECT_FALSE(BlocksSight(square_, {0, 0}, {-1, 3}));   // at a vertex, looking out
  EXPECT_TRUE(BlocksSight(square_, {0, 0}, {1, 1}));     // at a vertex, looking in
}

TEST_P(SquareTest, ChordsBlock) {
  // Both ends on the boundary: the open chord lies in the closed square.
  EXPECT_TRUE(Blocked(square_, {0, 2}, {4, 2}));
  EXPECT_TRUE(Blocked(square_, {0, 0}, {4, 4}));
  EXPECT_TRUE(Blocked(square_, {0, 0}, {4, 0}));  // an edge, end to end
  EXPECT_TRUE(Blocked(square_, {1, 0}, {3, 0}));  // part of an edge
}

TEST_P(SquareTest, TargetOnTheBoundaryIsSeenFromOutside) {
  EXPECT_FALSE(Blocked(square_, {-1, 2}, {0, 2}));
  EXPECT_FALSE(Blocked(square_, {-1, -1}, {0, 0}));
  EXPECT_FALSE(Blocked(square_, {6, 1}, {4, 3}));
}

TEST_P(SquareTest, ThroughAVertexBlocks) {
  // The open segment touches the closed square at one corner only.
  EXPECT_TRUE(Blocked(square_, {-1, 1}, {1, -1}));  // (0, 0)
  EXPECT_TRUE(Blocked(square_, {3, 5}, {5, 3}));    // (4, 4)
  // Along an edge's line, past the square: touches the whole edge.
  EXPECT_TRUE(Blocked(square_, {4, -2}, {4, 6}));
}

TEST_P(SquareTest, EmptyLineOfSightMeetsNothing) {
  EXPECT_FALSE(BlocksSight(square_, {2, 2}, {2, 2}));
}

INSTANTIATE_TEST_SUITE_P(BothWindings, SquareTest, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "clockwise" : "ccw"; });

// A U: the notch x in (2, 4), y in (1, 4] is outside the polygon, inside its
// convex hull.
const Occluder kU = Polygon{{{0, 0}, {6, 0}, {6, 4}, {4, 4}, {4, 1}, {2, 1}, {2, 4}, {0, 4}}};

TEST(ConcavePolygonTest, NotchIsOutside) {
  EXPECT_FALSE(Blocked(kU, {2.5, 3}, {3.5, 3}));  // across the notch
  EXPECT_FALSE(Blocked(kU, {3, 2}, {3, 7}));      // out of the notch's open top
  EXPECT_FALSE(Blocked(kU, {2, 4}, {4, 4}));      // vertex to vertex over the notch
  EXPECT_FALSE(Blocked(kU, {3, 3}, {3, 1}));      // the target on the notch's floor
  EXPECT_FALSE(Blocked(kU, {2, 2}, {4, 3}));      // wall to wall of the notch
}

TEST(ConcavePolygonTest, ArmsBlock) {
  EXPECT_TRUE(Blocked(kU, {1, 3}, {5, 3}));      // through both arms
  EXPECT_TRUE(Blocked(kU, {3, 2}, {7, 2}));      // through the right arm
  EXPECT_TRUE(Blocked(kU, {2.5, 1}, {3.5, 1}));  // along the notch's floor
  EXPECT_TRUE(Blocked(kU, {3, 0.5}, {3, 3}));    // from inside the base
  // Into the notch over the vertex (2, 4), the only point it shares with the
  // U (the line x + y = 6 has y > 4 wherever x < 2).
  EXPECT_TRUE(Blocked(kU, {1, 5}, {3, 3}));
  EXPECT_TRUE(Blocked(kU, {1.5, 4.5}, {3, 3}));
  // Steeper, it clears the corner: at x = 2 it is at y = 3 + 2.5 / 1.5 = 4.67.
  EXPECT_FALSE(Blocked(kU, {3, 3}, {1.5, 5.5}));
}

TEST(ConcavePolygonTest, CollinearAndRepeatedVertices) {
  // The square with an extra vertex mid-edge and a repeated corner.
  const Occluder square = Polygon{{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {4, 4}, {0, 4}}};
  EXPECT_TRUE(Blocked(square, {-1, 2}, {5, 2}));
  EXPECT_TRUE(Blocked(square, {1, 1}, {3, 3}));
  EXPECT_TRUE(Blocked(square, {2, -1}, {2, 1}));  // in through the extra vertex (2, 0)
  EXPECT_TRUE(Blocked(square, {3, 5}, {5, 3}));   // touching the repeated corner (4, 4)
  EXPECT_FALSE(Blocked(square, {2, 0}, {2, -3}));
  EXPECT_FALSE(Blocked(square, {-1, 5}, {5, 5}));
}

// ---------------------------------------------------------------------------
// Discs. The unit disc at the origin.

const Occluder kUnitDisc = Disc{{0, 0}, 1.0};

TEST(DiscTest, ThroughBlocks) {
  EXPECT_TRUE(Blocked(kUnitDisc, {-2, 0}, {2, 0}));
  EXPECT_TRUE(Blocked(kUnitDisc, {-2, 0.5}, {2, 0.5}));
}

TEST(DiscTest, TangentBlocks) {
  // Closest point (0, 1), distance exactly 1 = the radius.
  EXPECT_TRUE(Blocked(kUnitDisc, {-2, 1}, {2, 1}));
  EXPECT_TRUE(Blocked(kUnitDisc, {1, -3}, {1, 5}));
  EXPECT_FALSE(Blocked(kUnitDisc, {-2, 1.001}, {2, 1.001}));
  EXPECT_FALSE(Blocked(kUnitDisc, {-2, -1.001}, {2, -1.001}));
}

TEST(DiscTest, ShortOfTheDiscDoesNotBlock) {
  EXPECT_FALSE(Blocked(kUnitDisc, {-3, 0}, {-2, 0}));
  EXPECT_FALSE(Blocked(kUnitDisc, {2, 0}, {3, 0}));    // beyond it
  EXPECT_FALSE(Blocked(kUnitDisc, {-3, 0}, {-1, 0}));  // the target on its surface
  EXPECT_FALSE(Blocked(kUnitDisc, {-3, 3}, {0, 1}));
}

TEST(DiscTest, TargetInsideIsHidden) {
  EXPECT_TRUE(Blocked(kUnitDisc, {-3, 0}, {-0.5, 0}));
  EXPECT_TRUE(Blocked(kUnitDisc, {5, 5}, {0, 0}));
  EXPECT_TRUE(Blocked(kUnitDisc, {0.5, 0}, {0, 0.5}));  // both inside
}

TEST(DiscTest, SensorOnTheBoundary) {
  EXPECT_FALSE(BlocksSight(kUnitDisc, {1, 0}, {3, 0}));   // looking out
  EXPECT_FALSE(BlocksSight(kUnitDisc, {1, 0}, {1, 2}));   // along the tangent
  EXPECT_FALSE(BlocksSight(kUnitDisc, {1, 0}, {2, -1}));  // obliquely out
  EXPECT_TRUE(BlocksSight(kUnitDisc, {1, 0}, {0.5, 0}));  // looking in
  EXPECT_TRUE(BlocksSight(kUnitDisc, {1, 0}, {-3, 0}));   // looking through
  EXPECT_TRUE(BlocksSight(kUnitDisc, {1, 0}, {0, 1}));    // a chord to (0, 1)
}

TEST(DiscTest, ZeroRadiusIsAPoint) {
  const Occluder point = Disc{{0, 0}, 0.0};
  EXPECT_TRUE(Blocked(point, {-1, 0}, {1, 0}));
  EXPECT_TRUE(Blocked(point, {-1, -2}, {1, 2}));
  EXPECT_FALSE(Blocked(point, {-1, 1}, {1, 1}));
  EXPECT_FALSE(Blocked(point, {0, 0}, {1, 0}));
}

TEST(DiscTest, EmptyLineOfSightMeetsNothing) {
  EXPECT_FALSE(BlocksSight(kUnitDisc, {0, 0}, {0, 0}));
  EXPECT_FALSE(BlocksSight(kUnitDisc, {3, 0}, {3, 0}));
}

// ---------------------------------------------------------------------------
// IsValid.

TEST(OccluderIsValidTest, WellFormedShapes) {
  std::string why = "unchanged";
  EXPECT_TRUE(IsValid(kWall, &why));
  EXPECT_TRUE(IsValid(Segment{{1, 1}, {1, 1}}, &why));  // a point is a wall
  EXPECT_TRUE(IsValid(kU, &why));
  EXPECT_TRUE(IsValid(Polygon{{{0, 0}, {1, 0}, {0, 1}}}, &why));
  EXPECT_TRUE(IsValid(kUnitDisc, &why));
  EXPECT_TRUE(IsValid(Disc{{0, 0}, 0.0}, &why));
  EXPECT_TRUE(IsValid(kUnitDisc, nullptr));
}

TEST(OccluderIsValidTest, ReportsWhy) {
  struct Case {
    Occluder occluder;
    std::string why;
  };
  const Case cases[] = {
      {Segment{{kNan, 0}, {1, 1}}, "segment: coordinates must be finite"},
      {Segment{{0, 0}, {1, kInf}}, "segment: coordinates must be finite"},
      {Polygon{}, "polygon: needs at least 3 vertices"},
      {Polygon{{{0, 0}, {1, 1}}}, "polygon: needs at least 3 vertices"},
      {Polygon{{{0, 0}, {1, 0}, {0, -kInf}}}, "polygon: coordinates must be finite"},
      {Polygon{{{0, 0}, {kNan, 0}, {0, 1}}}, "polygon: coordinates must be finite"},
      {Disc{{kNan, 0}, 1.0}, "disc: center must be finite"},
      {Disc{{0, 0}, -1.0}, "disc: radius must be finite and >= 0"},
      {Disc{{0, 0}, kNan}, "disc: radius must be finite and >= 0"},
      {Disc{{0, 0}, kInf}, "disc: radius must be finite and >= 0"},
  };
  for (const Case& c : cases) {
    std::string why;
    EXPECT_FALSE(IsValid(c.occluder, &why)) << c.why;
    EXPECT_EQ(why, c.why);
    EXPECT_FALSE(IsValid(c.occluder, nullptr));
  }
}

// ---------------------------------------------------------------------------
// Exact oracle on a small integer grid.
//
// With integer coordinates in [0, 4], every parameter u at which the line of
// sight p + u d starts or stops meeting an occluder is a fraction whose
// denominator is at most 32: a crossing with an edge e is at
// Cross(s - p, e) / Cross(d, e), |Cross(d, e)| <= |d| |e| <= 32; a collinear
// edge's end and a disc's nearest point project to (x - p).d / |d|^2,
// |d|^2 <= 32. So the set of u in (0, 1) where the line of sight meets the
// occluder is empty, or contains such a fraction, or contains an interval
// between two of them (or 0 and 1) and therefore their mediant, whose
// denominator is at most 64. A disc's interior reached only near an end
// point is no exception: from an integer point strictly inside a disc of
// integer radius r <= 4 the line stays inside for u < 1 / (2 r |d|), more
// than 1/64. Testing every a/b, 0 < a < b <= 64, in exact integer
// arithmetic therefore decides BlocksSight exactly.

struct IntPoint {
  std::int64_t x = 0;
  std::int64_t y = 0;
};

std::int64_t IntCross(const IntPoint& a, const IntPoint& b) { return a.x * b.y - a.y * b.x; }
std::int64_t IntDot(const IntPoint& a, const IntPoint& b) { return a.x * b.x + a.y * b.y; }
IntPoint Minus(const IntPoint& a, const IntPoint& b) { return {a.x - b.x, a.y - b.y}; }
IntPoint Scaled(std::int64_t k, const IntPoint& a) { return {k * a.x, k * a.y}; }
Vec2 ToVec(const IntPoint& a) { return Vec2(static_cast<double>(a.x), static_cast<double>(a.y)); }

// Is the point x / scale on the closed segment [s, t]?
bool OnSegment(const IntPoint& x, std::int64_t scale, const IntPoint& s, const IntPoint& t) {
  const IntPoint e = Minus(t, s);
  const IntPoint y = Minus(x, Scaled(scale, s));
  if (e.x == 0 && e.y == 0) return y.x == 0 && y.y == 0;  // a point
  if (IntCross(e, y) != 0) return false;
  const std::int64_t along = IntDot(y, e);
  return along >= 0 && along <= scale * IntDot(e, e);
}

// Is the point x / scale in the closed polygon? On an edge, or a non-zero
// winding number (exact orientation signs, no division).
bool InClosedPolygon(const IntPoint& x, std::int64_t scale, const std::vector<IntPoint>& v) {
  int winding = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const IntPoint a = Scaled(scale, v[i]);
    const IntPoint b = Scaled(scale, v[(i + 1) % v.size()]);
    if (OnSegment(x, scale, v[i], v[(i + 1) % v.size()])) return true;
    const std::int64_t side = IntCross(Minus(b, a), Minus(x, a));
    if (a.y <= x.y) {
      if (b.y > x.y && side > 0) ++winding;
    } else if (b.y <= x.y && side < 0) {
      --winding;
    }
  }
  return winding != 0;
}

struct IntOccluder {
  enum class Kind { kSegment, kPolygon, kDisc } kind = Kind::kSegment;
  std::vector<IntPoint> points;  // segment: 2 ends; polygon: vertices; disc: centre
  std::int64_t radius = 0;

  bool Contains(const IntPoint& x, std::int64_t scale) const {
    switch (kind) {
      case Kind::kSegment:
        return OnSegment(x, scale, points[0], points[1]);
      case Kind::kPolygon:
        return InClosedPolygon(x, scale, points);
      case Kind::kDisc: {
        const IntPoint y = Minus(x, Scaled(scale, points[0]));
        return IntDot(y, y) <= scale * scale * radius * radius;
      }
    }
    return false;
  }

  std::string Describe() const {
    std::string text = kind == Kind::kSegment   ? "segment"
                       : kind == Kind::kPolygon ? "polygon"
                                                : "disc";
    for (const IntPoint& p : points) {
      text += " (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
    }
    if (kind == Kind::kDisc) text += " radius " + std::to_string(radius);
    return text;
  }

  Occluder ToOccluder() const {
    switch (kind) {
      case Kind::kSegment:
        return Segment{ToVec(points[0]), ToVec(points[1])};
      case Kind::kPolygon: {
        Polygon polygon;
        for (const IntPoint& p : points) polygon.vertices.push_back(ToVec(p));
        return polygon;
      }
      case Kind::kDisc:
        return Disc{ToVec(points[0]), static_cast<double>(radius)};
    }
    return Segment{};
  }
};

bool ExactOracle(const IntOccluder& occluder, const IntPoint& eye, const IntPoint& target) {
  const IntPoint d = Minus(target, eye);
  for (std::int64_t b = 2; b <= 64; ++b) {
    for (std::int64_t a = 1; a < b; ++a) {
      // The point eye + (a / b) d, times b.
      const IntPoint x{b * eye.x + a * d.x, b * eye.y + a * d.y};
      if (occluder.Contains(x, b)) return true;
    }
  }
  return false;
}

// Do the closed segments [a, b] and [c, d] meet? Exact.
bool ClosedSegmentsMeet(const IntPoint& a, const IntPoint& b, const IntPoint& c,
                        const IntPoint& d) {
  auto sign = [](std::int64_t v) { return (v > 0) - (v < 0); };
  const int d1 = sign(IntCross(Minus(b, a), Minus(c, a)));
  const int d2 = sign(IntCross(Minus(b, a), Minus(d, a)));
  const int d3 = sign(IntCross(Minus(d, c), Minus(a, c)));
  const int d4 = sign(IntCross(Minus(d, c), Minus(b, c)));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && OnSegment(c, 1, a, b)) || (d2 == 0 && OnSegment(d, 1, a, b)) ||
         (d3 == 0 && OnSegment(a, 1, c, d)) || (d4 == 0 && OnSegment(b, 1, c, d));
}

// Simple (edges meet only at shared vertices, adjacent edges do not fold
// back) with non-zero area.
bool IsSimple(const std::vector<IntPoint>& v) {
  const std::size_t n = v.size();
  std::int64_t twice_area = 0;
  for (std::size_t i = 0; i < n; ++i) twice_area += IntCross(v[i], v[(i + 1) % n]);
  if (twice_area == 0) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const IntPoint& a = v[i];
    const IntPoint& b = v[(i + 1) % n];
    const IntPoint& c = v[(i + 2) % n];
    // Adjacent edges a-b, b-c fold back when collinear and pointing apart.
    if (IntCross(Minus(b, a), Minus(c, b)) == 0 && IntDot(Minus(b, a), Minus(c, b)) <= 0) {
      return false;
    }
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (ClosedSegmentsMeet(a, b, v[j], v[(j + 1) % n])) return false;
    }
  }
  return true;
}

TEST(OccluderPropertyTest, MatchesExactOracleOnIntegerGrid) {
  std::mt19937_64 rng(20240611);
  auto coordinate = [&rng] { return static_cast<std::int64_t>(rng() % 5); };
  auto point = [&] { return IntPoint{coordinate(), coordinate()}; };
  int blocked[3] = {0, 0, 0};
  int cases[3] = {0, 0, 0};
  for (int trial = 0; trial < 9000; ++trial) {
    IntOccluder occluder;
    occluder.kind = static_cast<IntOccluder::Kind>(trial % 3);
    switch (occluder.kind) {
      case IntOccluder::Kind::kSegment:
        occluder.points = {point(), point()};
        break;
      case IntOccluder::Kind::kPolygon:
        do {
          occluder.points.resize(3 + rng() % 4);
          for (IntPoint& p : occluder.points) p = point();
        } while (!IsSimple(occluder.points));
        break;
      case IntOccluder::Kind::kDisc:
        occluder.points = {point()};
        occluder.radius = static_cast<std::int64_t>(rng() % 5);
        break;
    }
    const IntPoint eye = point();
    IntPoint target = point();
    while (target.x == eye.x && target.y == eye.y) target = point();

    const bool expected = ExactOracle(occluder, eye, target);
    const Occluder shape = occluder.ToOccluder();
    ASSERT_EQ(BlocksSight(shape, ToVec(eye), ToVec(target)), expected)
        << "trial " << trial << ", " << occluder.Describe() << ", eye (" << eye.x << ", " << eye.y
        << "), target (" << target.x << ", " << target.y << ")";
    ASSERT_EQ(BlocksSight(shape, ToVec(target), ToVec(eye)), expected)
        << "trial " << trial << ", " << occluder.Describe();
    ++cases[trial % 3];
    blocked[trial % 3] += expected;
  }
  // Both answers occur often for every shape, so the comparison has teeth.
  for (int kind = 0; kind < 3; ++kind) {
    std::cout << "shape " << kind << ": " << blocked[kind] << " of " << cases[kind] << " blocked\n";
    EXPECT_GT(blocked[kind], cases[kind] / 10);
    EXPECT_LT(blocked[kind], cases[kind] * 9 / 10);
  }
}

// ---------------------------------------------------------------------------
// Sampling oracle on random real-valued scenes.
//
// Discs and polygons: sample the open line of sight at the midpoints of N
// equal cells and take the signed distance of each sample to the occluder
// (negative inside). The distance is 1-Lipschitz and every point of the
// segment is within h / 2 of a sample (h = length / N), so a sample deeper
// than 1e-6 inside proves "blocked" and a smallest distance above h / 2 + 1e-6
// proves "not blocked"; anything between is a near-tangency and is skipped.
// Walls have no interior for a sample to land in; their oracle is the
// textbook orientation test on the four end points, decisive when every end
// point is farther than 1e-6 from the other segment's line.

constexpr int kSamples = 2000;
constexpr double kRobust = 1e-6;

double DistanceToSegment(const Vec2& p, const Vec2& s, const Vec2& t) {
  const Vec2 e = t - s;
  const double length2 = e.squaredNorm();
  const double u = length2 > 0 ? std::clamp((p - s).dot(e) / length2, 0.0, 1.0) : 0.0;
  return (p - (s + u * e)).norm();
}

// Signed distance to a closed polygon, by winding number.
double SignedDistance(const Polygon& polygon, const Vec2& p) {
  const auto& v = polygon.vertices;
  double distance = kInf;
  int winding = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    distance = std::min(distance, DistanceToSegment(p, a, b));
    const double side = Cross(b - a, p - a);
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && side > 0) ++winding;
    } else if (b.y() <= p.y() && side < 0) {
      --winding;
    }
  }
  return winding != 0 ? -distance : distance;
}

double SignedDistance(const Disc& disc, const Vec2& p) {
  return (p - disc.center).norm() - disc.radius;
}

enum class Verdict { kBlocked, kClear, kUnsure };

template <typename Shape>
Verdict SamplingOracle(const Shape& shape, const Vec2& eye, const Vec2& target) {
  double nearest = kInf;
  for (int k = 0; k < kSamples; ++k) {
    const double u = (k + 0.5) / kSamples;
    nearest = std::min(nearest, SignedDistance(shape, eye + u * (target - eye)));
  }
  const double half_cell = 0.5 * (target - eye).norm() / kSamples;
  if (nearest < -kRobust) return Verdict::kBlocked;
  if (nearest > half_cell + kRobust) return Verdict::kClear;
  return Verdict::kUnsure;
}

Verdict OrientationOracle(const Segment& wall, const Vec2& eye, const Vec2& target) {
  // Signed distances of each segment's end points from the other's line.
  auto side = [](const Vec2& a, const Vec2& b, const Vec2& p) {
    return Cross(b - a, p - a) / (b - a).norm();
  };
  if ((wall.to - wall.from).norm() < kRobust) return Verdict::kUnsure;
  const double e1 = side(wall.from, wall.to, eye);
  const double e2 = side(wall.from, wall.to, target);
  const double w1 = side(eye, target, wall.from);
  const double w2 = side(eye, target, wall.to);
  for (double s : {e1, e2, w1, w2}) {
    if (std::abs(s) <= kRobust) return Verdict::kUnsure;
  }
  return (e1 > 0) != (e2 > 0) && (w1 > 0) != (w2 > 0) ? Verdict::kBlocked : Verdict::kClear;
}

TEST(OccluderPropertyTest, MatchesSamplingOracleOnRandomScenes) {
  std::mt19937_64 rng(7);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); };
  auto random_point = [&] { return Vec2(uniform(-1, 11), uniform(-1, 11)); };
  int compared = 0;
  int blocked = 0;
  constexpr int kTrials = 3000;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Vec2 eye = random_point();
    const Vec2 target = random_point();
    Occluder occluder;
    Verdict verdict = Verdict::kUnsure;
    switch (trial % 3) {
      case 0: {
        const Segment wall{random_point(), random_point()};
        verdict = OrientationOracle(wall, eye, target);
        occluder = wall;
        break;
      }
      case 1: {
        // Star-shaped about a centre, so simple; often concave.
        const Vec2 centre(uniform(1, 9), uniform(1, 9));
        const int n = 3 + static_cast<int>(rng() % 7);
        std::vector<double> angles(n);
        for (double& a : angles) a = uniform(0, kTwoPi);
        std::sort(angles.begin(), angles.end());
        Polygon polygon;
        for (double a : angles) {
          polygon.vertices.push_back(centre + uniform(0.3, 3.0) * Vec2(std::cos(a), std::sin(a)));
        }
        verdict = SamplingOracle(polygon, eye, target);
        occluder = std::move(polygon);
        break;
      }
      default: {
        const Disc disc{Vec2(uniform(0, 10), uniform(0, 10)), uniform(0, 2.5)};
        verdict = SamplingOracle(disc, eye, target);
        occluder = disc;
        break;
      }
    }
    if (verdict == Verdict::kUnsure) continue;
    ++compared;
    blocked += verdict == Verdict::kBlocked;
    ASSERT_EQ(BlocksSight(occluder, eye, target), verdict == Verdict::kBlocked)
        << "trial " << trial << ", eye (" << eye.transpose() << "), target (" << target.transpose()
        << ")";
  }
  std::cout << compared << " of " << kTrials << " compared, " << blocked << " blocked\n";
  EXPECT_GT(compared, kTrials * 95 / 100);
  EXPECT_GT(blocked, compared / 10);
  EXPECT_LT(blocked, compared * 9 / 10);
}

}  // namespace
}  // namespace foa
