// PNG/SVG pictures (foa/simulation/pictures.h): the PNGs are decoded with
// cairo and probed pixel by pixel at places computed by hand from the
// documented layout (simulation/src/internal/picture_style.h) and
// transforms.
#include <cairo.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "foa/simulation/charts.h"

// The private style header (colours, layout, ticks) by its path in the tree.
#include "foa/check.h"
#include "foa/simulation/chart_style.h"

namespace foa::simulation {
namespace {

using internal::Rgb;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A decoded PNG, read pixel by pixel.
class DecodedPng {
 public:
  explicit DecodedPng(const std::string& png) {
    struct Reader {
      const std::string* bytes;
      size_t offset = 0;
    } reader{&png};
    const auto read = [](void* closure, unsigned char* data, unsigned int length) {
      Reader* r = static_cast<Reader*>(closure);
      if (r->bytes->size() - r->offset < length) return CAIRO_STATUS_READ_ERROR;
      std::memcpy(data, r->bytes->data() + r->offset, length);
      r->offset += length;
      return CAIRO_STATUS_SUCCESS;
    };
    surface_.reset(cairo_image_surface_create_from_png_stream(read, &reader));
    status_ = cairo_surface_status(surface_.get());
    cairo_surface_flush(surface_.get());
  }

  bool ok() const { return status_ == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_.get()); }
  int height() const { return cairo_image_surface_get_height(surface_.get()); }

  // 8-bit red, green, blue of pixel (x, y); every pixel is opaque, so
  // cairo's premultiplied storage holds the plain colour.
  std::array<int, 3> At(int x, int y) const {
    const unsigned char* row = cairo_image_surface_get_data(surface_.get()) +
                               y * cairo_image_surface_get_stride(surface_.get());
    uint32_t pixel;
    std::memcpy(&pixel, row + 4 * x, sizeof pixel);
    return {static_cast<int>((pixel >> 16) & 255), static_cast<int>((pixel >> 8) & 255),
            static_cast<int>(pixel & 255)};
  }

 private:
  struct Deleter {
    void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
  };
  std::unique_ptr<cairo_surface_t, Deleter> surface_;
  cairo_status_t status_ = CAIRO_STATUS_NULL_POINTER;
};

// Pixel (x, y) is `colour`, give or take 2 of 255 per channel (cairo's
// rounding through 16 bits).
testing::AssertionResult HasColour(const DecodedPng& image, double x, double y, const Rgb& colour) {
  const int px = static_cast<int>(std::floor(x)), py = static_cast<int>(std::floor(y));
  const std::array<int, 3> got = image.At(px, py);
  const std::array<int, 3> want = {static_cast<int>(std::lround(colour.r * 255)),
                                   static_cast<int>(std::lround(colour.g * 255)),
                                   static_cast<int>(std::lround(colour.b * 255))};
  for (int c = 0; c < 3; ++c) {
    if (std::abs(got[c] - want[c]) > 2) {
      return testing::AssertionFailure()
             << "pixel (" << px << ", " << py << ") is rgb(" << got[0] << ", " << got[1] << ", "
             << got[2] << "), want rgb(" << want[0] << ", " << want[1] << ", " << want[2] << ")";
    }
  }
  return testing::AssertionSuccess();
}

// ---- The 900 x 700 layout (picture_style.h; f = 1 at this size) ----
// Plot rectangle [64, 900 - 170] x [44, 700 - 52] = [64, 730] x [44, 648]:
// 666 wide, 604 high, centre (397, 346).
constexpr double kPlotLeft = 64.0, kPlotTop = 44.0, kPlotWidth = 666.0, kPlotHeight = 604.0;

// ---- Nice ticks ----

void ExpectTicks(const internal::Ticks& ticks, double step, const std::vector<double>& values) {
  EXPECT_NEAR(ticks.step, step, 1e-12);
  ASSERT_EQ(ticks.values.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(ticks.values[i], values[i], 1e-12);
}

TEST(NiceTicksTest, PicksTheSmallestOneTwoFiveStepThatFits) {
  // [0, 9], 8 intervals: step 1 gives 9 > 8, step 2 gives 4.5.
  ExpectTicks(internal::NiceTicks(0, 9, 8), 2, {0, 2, 4, 6, 8});
  // [-5, 105], 8: 110 / 8 = 13.75, so powers of 10: 10 gives 11 > 8, 20 gives 5.5.
  ExpectTicks(internal::NiceTicks(-5, 105, 8), 20, {0, 20, 40, 60, 80, 100});
  // [0.013, 0.087], 5: 0.074 / 5 = 0.0148; 0.01 gives 7.4 > 5, 0.02 gives 3.7.
  ExpectTicks(internal::NiceTicks(0.013, 0.087, 5), 0.02, {0.02, 0.04, 0.06, 0.08});
  // [0, 10], 2: steps 1 and 2 give 10 and 5; 5 gives exactly 2, which fits.
  ExpectTicks(internal::NiceTicks(0, 10, 2), 5, {0, 5, 10});
  // [0, 9.5], 1: 1, 2, 5 give 9.5, 4.75, 1.9 > 1, so the next power, 10.
  ExpectTicks(internal::NiceTicks(0, 9.5, 1), 10, {0});
}

TEST(NiceTicksTest, AxisWidensToWholeSteps) {
  ExpectTicks(internal::NiceAxis(0, 9, 8), 2, {0, 2, 4, 6, 8, 10});
  ExpectTicks(internal::NiceAxis(0, 9.5, 1), 10, {0, 10});
  // [-3.2, 7.9], 5: 11.1 / 5 = 2.22; 2 gives 5.55 > 5, 5 gives 2.22; widened
  // to [-5, 10].
  ExpectTicks(internal::NiceAxis(-3.2, 7.9, 5), 5, {-5, 0, 5, 10});
}

TEST(NiceTicksTest, DegenerateSpansBecomeUnitSpans) {
  // [3, 3] is taken as [3, 4]: 0.25 per interval, 0.1 and 0.2 give 10 and
  // 5 > 4 intervals, 0.5 gives 2.
  ExpectTicks(internal::NiceTicks(3, 3, 4), 0.5, {3, 3.5, 4});
  ExpectTicks(internal::NiceTicks(kNan, kNan, 4), 0.5, {0, 0.5, 1});
  ExpectTicks(internal::NiceTicks(0, kInf, 4), 0.5, {0, 0.5, 1});
  // Near 1e16 doubles are 2 apart: the tick multiples (2e16 + k, step 0.5)
  // no longer count up one by one, and the ticks still end.
  EXPECT_LE(internal::NiceTicks(1e16, 1e16 + 2, 8).values.size(), 1001u);
}

// ---- Scene snapshot ----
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
  EXPECT_TRUE(HasColour(image, U(20), V(40), internal::kSensorColour));
  // The range sensor at (90, 75): (639.2, 134.1), inside its square.
  EXPECT_TRUE(HasColour(image, U(90), V(75), internal::kSensorColour));
  // (10, 50): behind both cameras, off the 20 m grid, far from everything.
  EXPECT_TRUE(HasColour(image, U(10), V(50), internal::kBackgroundColour));
  // The disc's centre (50, 70): (397, 164.4).
  EXPECT_TRUE(HasColour(image, U(50), V(70), internal::kOccluderColour));
  // The segment's middle (75, 10): (548.4, 527.6), inside its 3.5 px line.
  EXPECT_TRUE(HasColour(image, U(75), V(10), internal::kOccluderColour));
  // The triangle's centroid (90, 58.3).
  EXPECT_TRUE(HasColour(image, U(90), V(175.0 / 3), internal::kOccluderColour));
}

TEST(SceneSnapshotTest, TrackLinesRunFromEachSensorToTheTruePosition) {
  SnapshotFixture fixture;
  const DecodedPng image(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  // Midpoints of camera 0 (20, 40) and camera 1 (20, 10) to the truth
  // (80, 40): (50, 40) and (50, 25), both within a pixel's diagonal of a
  // 2 px line's centre.
  EXPECT_TRUE(HasColour(image, U(50), V(40), internal::PaletteColour(0)));
  EXPECT_TRUE(HasColour(image, U(50), V(25), internal::PaletteColour(0)));
  // Without the track, the first midpoint lies in camera 0's shaded wedge.
  fixture.snapshot.tracks.clear();
  const DecodedPng untracked(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  EXPECT_FALSE(HasColour(untracked, U(50), V(40), internal::PaletteColour(0)));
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
  EXPECT_TRUE(HasColour(image, U(-2), V(45), internal::kBackgroundColour));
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
  EXPECT_TRUE(HasColour(image, U(20), V(40), internal::kSensorColour));
  EXPECT_TRUE(HasColour(image, U(50), V(70), internal::kOccluderColour));
  EXPECT_TRUE(HasColour(image, U(10), V(20), internal::kOccluderColour));  // the wall
  EXPECT_TRUE(HasColour(image, U(32), V(55), internal::kOccluderColour));  // the triangle
  EXPECT_TRUE(HasColour(image, U(27), V(55), internal::kBackgroundColour));
  EXPECT_TRUE(HasColour(image, U(10), V(50), internal::kBackgroundColour));
  // Track (3, 1, 0): camera 3 at (1.79e308, 40) to the truth (80, 40) runs
  // along y = 40 from the plot's right edge.
  EXPECT_TRUE(HasColour(image, U(100), V(40), internal::PaletteColour(0)));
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
  EXPECT_TRUE(HasColour(covered, U(10), V(50), internal::kOccluderColour));
  EXPECT_TRUE(HasColour(covered, U(100), V(80), internal::kOccluderColour));

  fixture.scene.occluders = {Disc{{50, -1e12}, 1e12 + 40}};
  const DecodedPng below(RenderSceneSnapshot(fixture.snapshot, ImageFormat::kPng));
  ASSERT_TRUE(below.ok());
  EXPECT_TRUE(HasColour(below, U(10), V(39), internal::kOccluderColour));
  EXPECT_TRUE(HasColour(below, U(100), V(38), internal::kOccluderColour));
  // Behind both cameras, so outside their shaded wedges.
  EXPECT_TRUE(HasColour(below, U(10), V(42), internal::kBackgroundColour));
  EXPECT_TRUE(HasColour(below, U(10), V(50), internal::kBackgroundColour));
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

// ---- Line chart ----
//
// "flat" is 2.5 with gaps, "falling" is 9 - step over 10 steps. x spans
// [0, 9]: u = 64 + 666 j / 9 = 64 + 74 j. y spans NiceAxis(0, 9, 604 / 60 =
// 10) = [0, 9] in steps of 1: v = 44 + 604 (9 - y) / 9, so y = 2.5 is row
// 44 + 436.2 = 480.2, halfway between grid lines. x grid: NiceTicks(0, 9, 8)
// = every 2 steps, u = 64, 212, 360, 508, 656.
double ChartU(double step) { return 64.0 + 74.0 * step; }
constexpr double kFlatRow = 44.0 + 604.0 * 6.5 / 9.0;

LineChart GappyChart() {
  LineChart chart;
  chart.title = "Valid tracks";
  chart.y_label = "tracks";
  chart.series.push_back({"flat", {2.5, 2.5, 2.5, 2.5, kNan, 2.5, kInf, 2.5, 2.5, 2.5}});
  chart.series.push_back({"falling", {9, 8, 7, 6, 5, 4, 3, 2, 1, 0}});
  chart.series.push_back({"nothing", {kNan, -kInf}});
  return chart;
}

TEST(LineChartTest, ConstantSeriesIsDrawnAtItsRowAndBreaksAtNonFiniteValues) {
  const DecodedPng image(RenderLineChart(GappyChart(), ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 900);
  EXPECT_EQ(image.height(), 700);
  const Rgb flat = internal::PaletteColour(0);
  EXPECT_TRUE(HasColour(image, ChartU(0.5), kFlatRow, flat));
  EXPECT_TRUE(HasColour(image, ChartU(2.5), kFlatRow, flat));
  EXPECT_TRUE(HasColour(image, ChartU(8.5), kFlatRow, flat));
  // Step 4 is NaN: no line on either side of it.
  EXPECT_TRUE(HasColour(image, ChartU(3.5), kFlatRow, internal::kBackgroundColour));
  EXPECT_TRUE(HasColour(image, ChartU(4.5), kFlatRow, internal::kBackgroundColour));
  // Step 5 stands alone (NaN before, +inf after): a dot of radius 2.
  EXPECT_TRUE(HasColour(image, ChartU(5), kFlatRow, flat));
  EXPECT_TRUE(HasColour(image, ChartU(5.5), kFlatRow, internal::kBackgroundColour));
  // "falling" crosses y = 2.5 at step 6.5 in its own colour.
  EXPECT_TRUE(HasColour(image, ChartU(6.5), kFlatRow, internal::PaletteColour(1)));
}

TEST(LineChartTest, TheFrameIsTheHandComputedPlotRectangle) {
  // The frame is stroked one pixel wide on pixel centres: columns 64 and
  // 64 + 666 = 730, rows 44 and 44 + 604 = 648, in the axis colour, with
  // background on both sides. The probes avoid the grid and both series
  // (at row 80 "falling" is near u = 104, "flat" runs along row 480).
  const DecodedPng image(RenderLineChart(GappyChart(), ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  const Rgb axis = internal::kAxisColour, paper = internal::kBackgroundColour;
  const double right = kPlotLeft + kPlotWidth, bottom = kPlotTop + kPlotHeight;
  for (const auto& [x, y] : {std::pair{kPlotLeft, 80.0}, std::pair{right, 300.0}}) {
    EXPECT_TRUE(HasColour(image, x, y, axis));
    EXPECT_TRUE(HasColour(image, x - 1, y, paper));
    EXPECT_TRUE(HasColour(image, x + 1, y, paper));
  }
  for (const auto& [x, y] : {std::pair{300.0, kPlotTop}, std::pair{100.0, bottom}}) {
    EXPECT_TRUE(HasColour(image, x, y, axis));
    EXPECT_TRUE(HasColour(image, x, y - 1, paper));
    EXPECT_TRUE(HasColour(image, x, y + 1, paper));
  }
}

TEST(LineChartTest, EmptyChartsDrawAxesOnly) {
  LineChart chart;
  EXPECT_TRUE(DecodedPng(RenderLineChart(chart, ImageFormat::kPng, {100, 100})).ok());
  chart.series.push_back({"one", {4.0}});
  EXPECT_TRUE(DecodedPng(RenderLineChart(chart, ImageFormat::kPng)).ok());
}

TEST(LineChartTest, TitleTextRendersAsInk) {
  // Dark pixels in the band above the plot come from the title's glyphs
  // only: none without a title, many with one.
  const auto dark_pixels_above_plot = [](const LineChart& chart) {
    const DecodedPng image(RenderLineChart(chart, ImageFormat::kPng));
    int dark = 0;
    for (int y = 0; y < static_cast<int>(kPlotTop) - 2; ++y) {
      for (int x = static_cast<int>(kPlotLeft); x < kPlotLeft + kPlotWidth; ++x) {
        dark += image.At(x, y)[0] < 128;
      }
    }
    return dark;
  };
  LineChart chart = GappyChart();
  EXPECT_GT(dark_pixels_above_plot(chart), 50);
  chart.title.clear();
  EXPECT_EQ(dark_pixels_above_plot(chart), 0);
}

TEST(LineChartTest, SvgCarriesTheTitle) {
  LineChart chart = GappyChart();
  chart.title = "Tracks & <errors>";
  const std::string svg = RenderLineChart(chart, ImageFormat::kSvg);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<title>Tracks &amp; &lt;errors&gt;</title>"), std::string::npos);
}

TEST(LineChartTest, CairoFailuresThrowRuntimeErrors) {
  // cairo image surfaces stop at 32767 pixels a side.
  try {
    RenderLineChart(GappyChart(), ImageFormat::kPng, {40000, 200});
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("cairo: "), std::string::npos) << error.what();
  }
  EXPECT_THROW(RenderLineChart(GappyChart(), ImageFormat::kSvg, {100, 20}), InvariantError);
}

// ---- Histograms ----
//
// bins = 10 on [0, 10]: bin k is u in [64 + 66.6 k, 64 + 66.6 (k + 1)].
// The x grid, NiceTicks(0, 10, 8), is every 2.
double HistogramU(double x) { return 64.0 + 66.6 * x; }

TEST(HistogramsTest, OneFullBinAmongEmptyOnes) {
  Histograms histograms;
  histograms.title = "Errors";
  histograms.panels = {{"greedy", std::vector<double>(20, 7.5)}};
  histograms.bins = 10;
  histograms.x_max = 10.0;
  const DecodedPng image(RenderHistograms(histograms, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 900);
  EXPECT_EQ(image.height(), 700);
  // One panel fills the plot: bottom row 648. Bin 7 holds all 20 and
  // reaches the top (NiceAxis(0, 20, 604 / 40 = 15): steps of 2, up to 20).
  // Probed at x = 7.2, clear of the dashed mean line at 7.5.
  const Rgb bar = internal::PaletteColour(0);
  const double low_row = 648 - 8, high_row = 44 + 20;
  EXPECT_TRUE(HasColour(image, HistogramU(7.2), low_row, bar));
  EXPECT_TRUE(HasColour(image, HistogramU(7.8), high_row, bar));
  for (double x : {0.5, 2.5, 5.5, 6.5, 8.5, 9.5}) {
    EXPECT_TRUE(HasColour(image, HistogramU(x), low_row, internal::kBackgroundColour)) << x;
  }
  // The mean line: ink at x = 7.5 in a dash (dashes of 4, gaps of 3, from
  // the panel's top, row 44).
  EXPECT_TRUE(HasColour(image, HistogramU(7.5), 44 + 1, internal::kInkColour));
}

TEST(HistogramsTest, SamplesAboveTheAxisLandInTheLastBin) {
  Histograms histograms;
  histograms.panels = {{"far", {15.0, 15.0, kNan, kInf}}};
  histograms.bins = 10;
  histograms.x_max = 10.0;
  const DecodedPng image(RenderHistograms(histograms, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_TRUE(HasColour(image, HistogramU(9.5), 640, internal::PaletteColour(0)));
  EXPECT_TRUE(HasColour(image, HistogramU(8.5), 640, internal::kBackgroundColour));
}

TEST(HistogramsTest, AxisEndsAtTheLargestSampleByDefault) {
  // x_max = 4, 4 bins of width 1: one sample in each, 4 in the last
  // (closed) bin. The mean, 7.5 / 4 = 1.875, is a dashed line clear of the
  // probes.
  Histograms histograms;
  histograms.panels = {{"each", {0.0, 1.5, 2.0, 4.0}}};
  histograms.bins = 4;
  const DecodedPng image(RenderHistograms(histograms, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  for (double x : {0.5, 1.5, 2.5, 3.5}) {
    EXPECT_TRUE(HasColour(image, 64.0 + 666.0 * x / 4.0, 640, internal::PaletteColour(0))) << x;
  }
}

TEST(HistogramsTest, PanelsStackTopToBottom) {
  // Two panels of (604 - 14) / 2 = 295 px: rows [44, 339] and [353, 648].
  Histograms histograms;
  histograms.panels = {{"first", std::vector<double>(5, 2.5)},
                       {"second", std::vector<double>(5, 7.5)}};
  histograms.bins = 10;
  histograms.x_max = 10.0;
  const DecodedPng image(RenderHistograms(histograms, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_TRUE(HasColour(image, HistogramU(2.2), 339 - 8, internal::PaletteColour(0)));
  EXPECT_TRUE(HasColour(image, HistogramU(7.2), 339 - 8, internal::kBackgroundColour));
  EXPECT_TRUE(HasColour(image, HistogramU(7.2), 648 - 8, internal::PaletteColour(1)));
  EXPECT_TRUE(HasColour(image, HistogramU(2.2), 648 - 8, internal::kBackgroundColour));
}

TEST(HistogramsTest, EdgeCasesAndPreconditions) {
  Histograms histograms;
  EXPECT_TRUE(DecodedPng(RenderHistograms(histograms, ImageFormat::kPng)).ok());  // no panels
  histograms.panels = {{"empty", {}}, {"odd", {kNan, -3.0, 1e300}}};
  EXPECT_TRUE(DecodedPng(RenderHistograms(histograms, ImageFormat::kPng)).ok());
  histograms.title = "Histograms";
  const std::string svg = RenderHistograms(histograms, ImageFormat::kSvg);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<title>Histograms</title>"), std::string::npos);
  histograms.bins = 0;
  EXPECT_THROW(RenderHistograms(histograms, ImageFormat::kPng), InvariantError);
  histograms.bins = 5;
  histograms.x_max = 0.0;
  EXPECT_THROW(RenderHistograms(histograms, ImageFormat::kPng), InvariantError);
}

TEST(ImageFormatTest, Extensions) {
  EXPECT_STREQ(ImageFormatExtension(ImageFormat::kPng), "png");
  EXPECT_STREQ(ImageFormatExtension(ImageFormat::kSvg), "svg");
}

}  // namespace
}  // namespace foa::simulation
