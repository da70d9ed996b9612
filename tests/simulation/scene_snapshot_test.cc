// The scene snapshot (foa/simulation/scene_snapshot.h): PNGs decoded and
// probed pixel by pixel (decoded_png.h) at places computed by hand from the
// chart kit's layout (chart_style.h) and the snapshot's world-to-picture
// transform.
#include "foa/simulation/scene_snapshot.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "city_scene.h"
#include "decoded_png.h"
#include "foa/check.h"
#include "foa/simulation/chart_style.h"

namespace foa::simulation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The 900 x 700 layout (chart_style.h; f = 1 at this size): the plot
// rectangle is [64, 730] x [44, 648], 666 wide, 604 high, centre (397, 346).
//
// Region [0, 100] x [0, 80] holds every sensor, so B = the region widened by
// 5% of 100 = 5 m: [-5, 105] x [-5, 85], 110 x 90 m, centre (50, 40).
// s = min(666 / 110, 604 / 90) = min(6.0545, 6.7111) = 666 / 110 px/m, and
//   u = 397 + s (x - 50),   v = 346 - s (y - 40).
// Grid: NiceTicks(-5, 105, 666 / 80 = 8) is every 20 m in x; the drawn
// height is 90 s = 544.9 px, NiceTicks(-5, 85, 6) also every 20 m.
constexpr double kScale = 666.0 / 110.0;
double U(double x) { return 397.0 + kScale * (x - 50.0); }
double V(double y) { return 346.0 - kScale * (y - 40.0); }

struct SnapshotFixture {
  Scene scene;
  SceneSnapshot snapshot;

  SnapshotFixture() {
    Sensor camera0 = Sensor::Bearing({20, 40});  // looks along +x, 60 degree wedge
    camera0.field_of_view = kPi / 3;
    Sensor camera1 = Sensor::Bearing({20, 10});
    camera1.field_of_view = kPi / 3;
    Sensor ranger = Sensor::Range({90, 75});
    ranger.max_range = 10;
    scene.sensors = {camera0, camera1, ranger};
    scene.occluders = {Disc{{50, 70}, 4.0}, Segment{{60, 10}, {90, 10}},
                       Polygon{{{85, 55}, {95, 55}, {90, 65}}}};
    snapshot.title = "Step 12";
    snapshot.scene = &scene;
    snapshot.region = Region::Box({0, 0}, {100, 80});
    snapshot.true_positions = {{80, 40}};
    TargetBelief belief;
    belief.mean = {79, 41};
    belief.particles.resize(2, 40);
    for (int p = 0; p < 40; ++p) {
      belief.particles.col(p) = Vec2(79 + std::cos(p), 41 + std::sin(p));
    }
    belief.weights = Eigen::VectorXd::Constant(40, 1.0 / 40);
    snapshot.beliefs = {belief};
    snapshot.tracks = {{0, 1, 0}};
  }
};

TEST(SceneSnapshotTest, ImageHasTheRequestedSize) {
  SnapshotFixture fixture;
  const DecodedPng image(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng, {640, 480}));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 640);
  EXPECT_EQ(image.height(), 480);
}

TEST(SceneSnapshotTest, ThingsAreWhereTheTransformPutsThem) {
  SnapshotFixture fixture;
  const DecodedPng image(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  ASSERT_EQ(image.width(), 900);
  ASSERT_EQ(image.height(), 700);
  // Camera 0 at (20, 40): (397 - 30 s, 346) = (215.4, 346), inside its
  // 7-pixel triangle.
  EXPECT_TRUE(HasColour(image, U(20), V(40), kSensorColour));
  // The range sensor at (90, 75): (639.2, 134.1), inside its square.
  EXPECT_TRUE(HasColour(image, U(90), V(75), kSensorColour));
  // (10, 50): behind both cameras, off the 20 m grid, far from everything.
  EXPECT_TRUE(HasColour(image, U(10), V(50), kBackgroundColour));
  // The disc's centre (50, 70): (397, 164.4).
  EXPECT_TRUE(HasColour(image, U(50), V(70), kOccluderColour));
  // The segment's middle (75, 10): (548.4, 527.6), inside its 3.5 px line.
  EXPECT_TRUE(HasColour(image, U(75), V(10), kOccluderColour));
  // The triangle's centroid (90, 58.3).
  EXPECT_TRUE(HasColour(image, U(90), V(175.0 / 3), kOccluderColour));
}

TEST(SceneSnapshotTest, TrackLinesRunFromEachSensorToTheTruePosition) {
  SnapshotFixture fixture;
  const DecodedPng image(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  // Midpoints of camera 0 (20, 40) and camera 1 (20, 10) to the truth
  // (80, 40): (50, 40) and (50, 25), both within a pixel's diagonal of a
  // 2 px line's centre.
  EXPECT_TRUE(HasColour(image, U(50), V(40), PaletteColour(0)));
  EXPECT_TRUE(HasColour(image, U(50), V(25), PaletteColour(0)));
  // Without the track, the first midpoint lies in camera 0's shaded wedge.
  fixture.snapshot.tracks.clear();
  const DecodedPng untracked(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  EXPECT_FALSE(HasColour(untracked, U(50), V(40), PaletteColour(0)));
}

TEST(SceneSnapshotTest, FieldOfViewIsShadedInFrontOnly) {
  SnapshotFixture fixture;
  fixture.snapshot.tracks.clear();
  const DecodedPng image(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  // (45, 45) is 11 degrees off camera 0's heading, inside its 30 degree
  // half-angle: white under 5% of the sensor colour, 255 - 0.05 (255 - 41)
  // = 244.3 in red. (-2, 45), behind it, stays white.
  const std::array<int, 3> in_front = image.At(static_cast<int>(U(45)), static_cast<int>(V(45)));
  EXPECT_NEAR(in_front[0], 244, 2);
  EXPECT_TRUE(HasColour(image, U(-2), V(45), kBackgroundColour));
}

TEST(SceneSnapshotTest, ManyParticlesAndOddGeometryStillDraw) {
  // 10 targets of 1000 particles (500 drawn each), an omnidirectional
  // camera, a disc region, a target without a true position's partner
  // belief, non-finite particles.
  Scene scene;
  Sensor omni = Sensor::Bearing({0, 0});
  Sensor narrow = Sensor::Bearing({10, 0});
  narrow.field_of_view = 0.2;
  narrow.max_range = 5;
  scene.sensors = {omni, narrow, Sensor::Range({-10, 0})};
  SceneSnapshot snapshot;
  snapshot.title = "Crowded";
  snapshot.scene = &scene;
  snapshot.region = Region::Circle({0, 0}, 20);
  for (int target = 0; target < 10; ++target) {
    TargetBelief belief;
    belief.mean = {target - 5.0, 2.0 * target - 10.0};
    belief.particles.resize(2, 1000);
    for (int p = 0; p < 1000; ++p) {
      belief.particles.col(p) = belief.mean + Vec2(std::cos(p * 0.1), std::sin(p * 0.37));
    }
    belief.particles(0, 7) = kNan;
    belief.particles(1, 8) = kInf;
    snapshot.beliefs.push_back(belief);
    snapshot.true_positions.push_back(belief.mean + Vec2(0.3, -0.2));
  }
  snapshot.tracks = {{0, 1, 3}, {0, 2, 9}};
  const DecodedPng image(RenderSceneSnapshot(snapshot, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 900);
  const std::string svg = RenderSceneSnapshot(snapshot, ImageFormat::kSvg);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);

  // Tracks fall back to the means when there are no true positions.
  snapshot.true_positions.clear();
  EXPECT_TRUE(DecodedPng(RenderSceneSnapshot(snapshot, ImageFormat::kPng)).ok());
  // A default region and no targets: B is the sensors' box.
  SceneSnapshot bare;
  bare.scene = &scene;
  EXPECT_TRUE(DecodedPng(RenderSceneSnapshot(bare, ImageFormat::kPng)).ok());
}

// Geometry far beyond the region, down to the largest double: B stays the
// fixture's (a sensor more than the region's larger side away does not
// widen it), nothing near the region moves, and cairo, which once refused
// the transform ("invalid matrix") or drew garbage, gets coordinates it can
// hold. The far camera's track line is cut at the plot's edge.
TEST(SceneSnapshotTest, FarGeometryIsClippedAndTheRegionKeepsItsScale) {
  SnapshotFixture fixture;
  fixture.scene.sensors.push_back(Sensor::Bearing({1.79e308, 40}));
  fixture.scene.sensors.push_back(Sensor::Range({-1e6, -1e6}));
  // A wall from the far camera's line to past the largest double's half,
  // and a triangle with one vertex at 1e300: inside the plot, its sides
  // run straight up from (30, 0) and (34, 0).
  fixture.scene.occluders.push_back(Segment{{-1e300, 20}, {1e300, 20}});
  fixture.scene.occluders.push_back(Polygon{{{30, 0}, {34, 0}, {32, 1e300}}});
  fixture.snapshot.tracks.push_back({3, 1, 0});
  for (const ImageFormat format : {ImageFormat::kPng, ImageFormat::kSvg}) {
    EXPECT_FALSE(RenderSceneSnapshot(fixture.snapshot, format).empty());
  }
  const DecodedPng image(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_TRUE(HasColour(image, U(20), V(40), kSensorColour));
  EXPECT_TRUE(HasColour(image, U(50), V(70), kOccluderColour));
  EXPECT_TRUE(HasColour(image, U(10), V(20), kOccluderColour));  // the wall
  EXPECT_TRUE(HasColour(image, U(32), V(55), kOccluderColour));  // the triangle
  EXPECT_TRUE(HasColour(image, U(27), V(55), kBackgroundColour));
  EXPECT_TRUE(HasColour(image, U(10), V(50), kBackgroundColour));
  // Track (3, 1, 0): camera 3 at (1.79e308, 40) to the truth (80, 40) runs
  // along y = 40 from the plot's right edge.
  EXPECT_TRUE(HasColour(image, U(100), V(40), PaletteColour(0)));
}

// A disc of radius 1e300 covers the whole plot; one of radius 1e12 + 40
// about (50, -1e12) ends at y = 40, nearly straight across it. cairo_arc
// would take ever longer on such radii (1e300 never ends); the first fills
// the plot, the second is its arc across the plot.
TEST(SceneSnapshotTest, DiscsFarLargerThanThePlotAreDrawnWithoutHanging) {
  SnapshotFixture fixture;
  fixture.snapshot.tracks.clear();
  fixture.scene.occluders = {Disc{{50, 50}, 1e300}};
  const DecodedPng covered(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  ASSERT_TRUE(covered.ok());
  EXPECT_TRUE(HasColour(covered, U(10), V(50), kOccluderColour));
  EXPECT_TRUE(HasColour(covered, U(100), V(80), kOccluderColour));

  fixture.scene.occluders = {Disc{{50, -1e12}, 1e12 + 40}};
  const DecodedPng below(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  ASSERT_TRUE(below.ok());
  EXPECT_TRUE(HasColour(below, U(10), V(39), kOccluderColour));
  EXPECT_TRUE(HasColour(below, U(100), V(38), kOccluderColour));
  // Behind both cameras, so outside their shaded wedges.
  EXPECT_TRUE(HasColour(below, U(10), V(42), kBackgroundColour));
  EXPECT_TRUE(HasColour(below, U(10), V(50), kBackgroundColour));
  EXPECT_FALSE(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kSvg).empty());
}

TEST(SceneSnapshotTest, BrokenPreconditionsAreChecked) {
  SnapshotFixture fixture;
  EXPECT_THROW(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng, {99, 700}), InvariantError);
  SceneSnapshot bad_track = fixture.snapshot;
  bad_track.tracks = {{0, 3, 0}};  // sensor 3 of 3
  EXPECT_THROW(RenderSceneSnapshot(bad_track, ImageFormat::kPng), InvariantError);
  bad_track.tracks = {{0, 1, 1}};  // target 1 of 1
  EXPECT_THROW(RenderSceneSnapshot(bad_track, ImageFormat::kPng), InvariantError);
  SceneSnapshot no_scene = fixture.snapshot;
  no_scene.scene = nullptr;
  EXPECT_THROW(RenderSceneSnapshot(no_scene, ImageFormat::kPng), InvariantError);
}

// The city of city_scene.h, 3,200 cameras: drawn through its window about
// the cluster (scene_view_test.cc works the window out), [699.0, 1125.0] x
// [1197.0, 1623.0], side w = 426.009 m. It is square, so it fills the plot's
// height: s = 604 / w px/m, 604 px wide, centred: left edge 64 + (666 -
// 604) / 2 = 95, and
//   u = 95 + s (x - 698.995),   v = 44 + s (1623.005 - y).
// Grid: NiceTicks over 426 m in 604 px (7 intervals) is every 100 m.
namespace city {
const double kHalfSide = 1100.0 * std::sqrt(120.0 / 3200.0);
const double kScale = 604.0 / (2 * kHalfSide);
double U(double x) { return 95.0 + kScale * (x - (912 - kHalfSide)); }
double V(double y) { return 44.0 + kScale * ((1410 + kHalfSide) - y); }
// The overview: the legend has 11 rows of 18 px from y = 52 (camera,
// occluder, true position, estimate, particles, sensor pair, tasked
// camera's view and four lines of text), so it ends at 250; the captions
// take 30 px, and the overview is the square of side min(900 - 8 - 748,
// 648 - 280) = 144 at (748, 280) showing B = [-100, 2100]^2.
constexpr double kOverviewScale = 144.0 / 2200.0;
double OverviewU(double x) { return 748.0 + kOverviewScale * (x + 100); }
double OverviewV(double y) { return 280.0 + kOverviewScale * (2100 - y); }
}  // namespace city

TEST(SceneSnapshotTest, ACitySvgStaysSmall) {
  const CityScene fixture;
  const std::string svg = RenderSceneSnapshot(fixture.snapshot, ImageFormat::kSvg);
  // Drawn whole, its 3,200 wedges, 3,200 cameras and 21 x 500 particles
  // take 2.96 MB. The window draws 204 cameras, 10 wedge outlines, 5 x 50
  // particles, 10 track lines and one building, about 500 elements of a few
  // hundred bytes each (154 kB today), and the overview is one 40 x 40
  // image: under 250 kB.
  EXPECT_LT(svg.size(), 250'000u);
  EXPECT_NE(svg.find("<image"), std::string::npos);  // the overview's heat map
}

TEST(SceneSnapshotTest, ACityPictureIsMostlyBackground) {
  const CityScene fixture;
  const DecodedPng image(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  // Not background: 204 camera triangles of ~60 px^2 (3.4% of the 604 x
  // 604 window), 9 grid lines of 604 px (1.5%), the 50 m building (1.4%),
  // 10 wedge outlines of ~750 px by 0.8 px (about 2% with antialiasing), 10
  // track lines of ~40 px by 2 px, five particle rings and five ringed
  // dots: about 10% in all, so more than 80% is background (90% today).
  // Drawn whole, only 52% is: every pixel from x = 0 to 1055 (the cameras'
  // reach) lies under some camera's shaded wedge.
  long long background = 0;
  for (int y = 44; y < 648; ++y) {
    for (int x = 95; x < 699; ++x) background += HasColour(image, x, y, kBackgroundColour);
  }
  EXPECT_GT(static_cast<double>(background) / (604.0 * 604.0), 0.8);
  // (1060, 1330): right of every camera and wedge, off the grid.
  EXPECT_TRUE(HasColour(image, city::U(1060), city::V(1330), kBackgroundColour));
  // The building's centre (1025, 1475), and a camera (800, 1300).
  EXPECT_TRUE(HasColour(image, city::U(1025), city::V(1475), kOccluderColour));
  EXPECT_TRUE(HasColour(image, city::U(800), city::V(1300), kSensorColour));
  // The busiest target's true position (912, 1410), 14 px from the
  // cluster's others, drawn over its particles and its track lines.
  EXPECT_TRUE(HasColour(image, city::U(912), city::V(1410), PaletteColour(16)));
}

TEST(SceneSnapshotTest, TheCityOverviewShadesCamerasPerCellAndOutlinesTheWindow) {
  const CityScene fixture;
  const DecodedPng image(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  // 55 m cells from -100: cell (10, 10) is [450, 505)^2, which holds the
  // cameras x, y in {450, 475, 500}: 9, the most any cell holds, so it is
  // the sensor colour at full opacity. Its centre (477.5, 477.5) is
  // (785.8, 386.2), inside its 3.6 px square.
  EXPECT_TRUE(HasColour(image, city::OverviewU(477.5), city::OverviewV(477.5), kSensorColour));
  // (1500, 1000): no camera right of x = 975.
  EXPECT_TRUE(HasColour(image, city::OverviewU(1500), city::OverviewV(1000), kBackgroundColour));
  // The window's left edge x = 699.0 at u = 800.3, 1.5 px wide, at the
  // cluster's height.
  EXPECT_TRUE(HasColour(image, 800.5, city::OverviewV(1410), kWindowColour));
}

}  // namespace
}  // namespace foa::simulation
