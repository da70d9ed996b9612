#include "foa/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "foa/occluder.h"
#include "foa/sensor.h"
#include "foa/target_belief.h"

namespace foa {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A scene with one sensor.
Scene OneSensor(const Sensor& sensor) {
  Scene scene;
  scene.sensors.push_back(sensor);
  return scene;
}

Sensor Camera(const Vec2& position, double heading, double field_of_view) {
  Sensor camera = Sensor::Bearing(position);
  camera.heading = heading;
  camera.field_of_view = field_of_view;
  return camera;
}

// The point at `distance` from `origin` in direction `angle`.
Vec2 Polar(const Vec2& origin, double angle, double distance) {
  return origin + distance * Vec2(std::cos(angle), std::sin(angle));
}

TEST(SceneSeesTest, ExactlyAtMaxRangeIsSeen) {
  Sensor sensor = Sensor::Bearing({1, 2});
  sensor.max_range = 5.0;
  const Scene scene = OneSensor(sensor);
  // (4, 6) - (1, 2) = (3, 4), of length exactly 5.
  EXPECT_TRUE(scene.Sees(0, {4, 6}));
  EXPECT_TRUE(scene.Sees(0, {-2, -2}));  // (-3, -4)
  EXPECT_TRUE(scene.Sees(0, {6, 2}));
  EXPECT_FALSE(scene.Sees(0, {4, 6.001}));
  EXPECT_FALSE(scene.Sees(0, {6.001, 2}));
  EXPECT_FALSE(scene.Sees(0, {100, 100}));
}

TEST(SceneSeesTest, DefaultRangeIsUnlimited) {
  const Scene scene = OneSensor(Sensor::Bearing({0, 0}));
  EXPECT_TRUE(scene.Sees(0, {1e6, -1e6}));
  EXPECT_TRUE(scene.Sees(0, {-1e12, 3}));
}

TEST(SceneSeesTest, FieldOfViewWedgeIncludesItsEdges) {
  // Heading 0, a quarter-turn wedge: edges at +-pi/4, through (1, +-1);
  // atan2(1, 1) is pi/4 correctly rounded, the same double as kPi / 4.
  const Scene scene = OneSensor(Camera({0, 0}, 0.0, kPi / 2));
  EXPECT_TRUE(scene.Sees(0, {1, 0}));
  EXPECT_TRUE(scene.Sees(0, {1, 1}));
  EXPECT_TRUE(scene.Sees(0, {1, -1}));
  EXPECT_TRUE(scene.Sees(0, {3, 3}));
  EXPECT_FALSE(scene.Sees(0, {1, 1.001}));
  EXPECT_FALSE(scene.Sees(0, {1, -1.001}));
  EXPECT_FALSE(scene.Sees(0, {0, 1}));
  EXPECT_FALSE(scene.Sees(0, {-1, 0}));
  EXPECT_FALSE(scene.Sees(0, {-1, -0.001}));
}

TEST(SceneSeesTest, HalfPlaneWedge) {
  // Heading pi/2, field of view pi: the upper half plane with the x axis.
  // Off-axis angles of (1, 0) and (-1, 0) are -pi/2 and pi/2 exactly.
  const Scene scene = OneSensor(Camera({0, 0}, kPi / 2, kPi));
  EXPECT_TRUE(scene.Sees(0, {1, 0}));
  EXPECT_TRUE(scene.Sees(0, {-1, 0}));
  EXPECT_TRUE(scene.Sees(0, {0, 7}));
  EXPECT_FALSE(scene.Sees(0, {1, -1e-9}));
  EXPECT_FALSE(scene.Sees(0, {-1, -1e-9}));
  EXPECT_FALSE(scene.Sees(0, {0, -7}));
}

TEST(SceneSeesTest, WedgeIsRelativeToTheSensorPosition) {
  // The wedge of the first test, moved to (10, -5).
  const Scene scene = OneSensor(Camera({10, -5}, 0.0, kPi / 2));
  EXPECT_TRUE(scene.Sees(0, {11, -4}));
  EXPECT_TRUE(scene.Sees(0, {20, -5}));
  EXPECT_FALSE(scene.Sees(0, {1, 0}));  // behind it
  EXPECT_FALSE(scene.Sees(0, {10, -4}));
}

TEST(SceneSeesTest, WedgeStraddlingThePiCut) {
  // Looking along -x with a 1 rad wedge: directions pi - 0.5 .. pi and
  // -pi .. -pi + 0.5 are inside, though atan2 jumps from pi to -pi there.
  const Vec2 eye(2, 3);
  for (double heading : {kPi, -kPi, kPi + 4 * kTwoPi, -kPi - 3 * kTwoPi}) {
    const Scene scene = OneSensor(Camera(eye, heading, 1.0));
    for (double off_axis : {-0.45, -0.2, -1e-3, 0.0, 1e-3, 0.2, 0.45}) {
      EXPECT_TRUE(scene.Sees(0, Polar(eye, kPi + off_axis, 3.0)))
          << "heading " << heading << ", off axis " << off_axis;
    }
    for (double off_axis : {-0.55, -1.0, 0.55, 1.0, kPi}) {
      EXPECT_FALSE(scene.Sees(0, Polar(eye, kPi + off_axis, 3.0)))
          << "heading " << heading << ", off axis " << off_axis;
    }
  }
}

TEST(SceneSeesTest, HeadingNearPiSeesAcrossTheCut) {
  // Heading 3.1, wedge 0.2: from 3.0 to 3.2, i.e. up to -3.083 across the cut.
  const Vec2 eye(0, 0);
  const Scene scene = OneSensor(Camera(eye, 3.1, 0.2));
  EXPECT_TRUE(scene.Sees(0, Polar(eye, 3.05, 1.0)));
  EXPECT_TRUE(scene.Sees(0, Polar(eye, -3.1, 1.0)));   // -3.1 - 3.1 + 2 pi = 0.083 off axis
  EXPECT_FALSE(scene.Sees(0, Polar(eye, -3.0, 1.0)));  // -3.0 - 3.1 + 2 pi = 0.183 off axis
  EXPECT_FALSE(scene.Sees(0, Polar(eye, 2.95, 1.0)));
  // The same wedge, its heading given as 3.1 - 2 pi = -3.18.
  const Scene wrapped = OneSensor(Camera(eye, 3.1 - kTwoPi, 0.2));
  EXPECT_TRUE(wrapped.Sees(0, Polar(eye, 3.05, 1.0)));
  EXPECT_TRUE(wrapped.Sees(0, Polar(eye, -3.1, 1.0)));
  EXPECT_FALSE(wrapped.Sees(0, Polar(eye, -3.0, 1.0)));
}

TEST(SceneSeesTest, OmnidirectionalByDefault) {
  Sensor camera = Sensor::Bearing({0, 0});
  camera.heading = 1.3;  // irrelevant when the wedge is the whole circle
  EXPECT_EQ(camera.field_of_view, kTwoPi);
  for (double fov : {kTwoPi, 7.0, 100.0}) {
    camera.field_of_view = fov;
    const Scene scene = OneSensor(camera);
    for (int k = 0; k < 16; ++k) {
      EXPECT_TRUE(scene.Sees(0, Polar({0, 0}, k * kTwoPi / 16, 2.0))) << fov << " " << k;
    }
    EXPECT_TRUE(scene.Sees(0, Polar({0, 0}, 1.3 + kPi, 2.0))) << fov;  // right behind
  }
}

TEST(SceneSeesTest, JustUnderAFullCircleHidesWhatIsBehind) {
  // A wedge of 2 pi - 0.01 misses the 0.01 rad straight behind.
  const Scene scene = OneSensor(Camera({0, 0}, 0.0, kTwoPi - 0.01));
  EXPECT_FALSE(scene.Sees(0, {-1, 0}));
  EXPECT_FALSE(scene.Sees(0, Polar({0, 0}, kPi - 0.004, 1.0)));
  EXPECT_TRUE(scene.Sees(0, Polar({0, 0}, kPi - 0.006, 1.0)));
  EXPECT_TRUE(scene.Sees(0, Polar({0, 0}, -kPi + 0.006, 1.0)));
  EXPECT_TRUE(scene.Sees(0, {0, -1}));
}

TEST(SceneSeesTest, RangeSensorsIgnoreHeadingAndFieldOfView) {
  Sensor ranger = Sensor::Range({0, 0});
  ranger.heading = 1.0;
  ranger.field_of_view = 0.1;
  ranger.max_range = 4.0;
  const Scene scene = OneSensor(ranger);
  for (int k = 0; k < 12; ++k) {
    EXPECT_TRUE(scene.Sees(0, Polar({0, 0}, k * kTwoPi / 12, 3.9))) << k;
    EXPECT_FALSE(scene.Sees(0, Polar({0, 0}, k * kTwoPi / 12, 4.1))) << k;
  }
  EXPECT_TRUE(scene.Sees(0, {4, 0}));  // range still closed
}

TEST(SceneSeesTest, OccludersBlockPerSensor) {
  // A wall x = 2, y in [-1, 1] between sensor 0 at the origin and (4, 0);
  // sensor 1 at (4, 4) looks down at the same point past it.
  Scene scene;
  scene.sensors.push_back(Sensor::Bearing({0, 0}));
  scene.sensors.push_back(Sensor::Bearing({4, 4}));
  scene.occluders.push_back(Segment{{2, -1}, {2, 1}});
  EXPECT_FALSE(scene.Sees(0, {4, 0}));
  EXPECT_TRUE(scene.Sees(1, {4, 0}));
  EXPECT_TRUE(scene.Sees(0, {4, 4}));  // over the wall's end
  EXPECT_TRUE(scene.Sees(0, {2, 1}));  // the wall's end itself
  // A second occluder hides what the first left open.
  scene.occluders.push_back(Disc{{4, 2}, 0.5});
  EXPECT_FALSE(scene.Sees(1, {4, 0}));
  EXPECT_FALSE(scene.Sees(0, {4, 0}));
  EXPECT_TRUE(scene.Sees(0, {0, 4}));
  // A polygon around the target hides it from everyone.
  scene.occluders.push_back(Polygon{{{-1, 5}, {1, 5}, {1, 7}, {-1, 7}}});
  EXPECT_FALSE(scene.Sees(0, {0, 6}));
  EXPECT_FALSE(scene.Sees(1, {0, 6}));
}

TEST(SceneSeesTest, SensorMountedOnAWallSeesAwayFromIt) {
  Scene scene;
  scene.sensors.push_back(Camera({2, 0}, kPi / 2, kPi));  // on the wall, facing +y
  scene.occluders.push_back(Segment{{0, 0}, {4, 0}});
  EXPECT_TRUE(scene.Sees(0, {2, 3}));
  EXPECT_TRUE(scene.Sees(0, {-5, 1}));
  EXPECT_FALSE(scene.Sees(0, {5, 0}));   // along the wall: the wedge's edge, but blocked
  EXPECT_FALSE(scene.Sees(0, {2, -3}));  // behind: outside the wedge
}

TEST(SceneSeesTest, TargetAtTheSensorIsSeen) {
  // Even looking away, with a tiny range, inside a pillar.
  Sensor camera = Camera({1, 1}, kPi, 0.1);
  camera.max_range = 1e-3;
  Scene scene = OneSensor(camera);
  scene.occluders.push_back(Disc{{1, 1}, 2.0});
  scene.occluders.push_back(Polygon{{{0, 0}, {3, 0}, {3, 3}, {0, 3}}});
  EXPECT_TRUE(scene.Sees(0, {1, 1}));
  EXPECT_FALSE(scene.Sees(0, {0.9995, 1}));  // in the wedge and range, but inside the pillar
}

// ---------------------------------------------------------------------------
// Validation.

TEST(SensorIsValidTest, FactoriesAreValid) {
  std::string why;
  EXPECT_TRUE(Sensor::Bearing({1, 2}).IsValid(&why)) << why;
  EXPECT_TRUE(Sensor::Range({1, 2}).IsValid(&why)) << why;
  EXPECT_TRUE(Sensor::Bearing({1, 2}).IsValid(nullptr));
  EXPECT_EQ(Sensor::Bearing({0, 0}).sigma, Sensor::kDefaultBearingSigma);
  EXPECT_EQ(Sensor::Range({0, 0}).sigma, Sensor::kDefaultRangeSigma);
  EXPECT_EQ(Sensor::Range({0, 0}).kind, SensorKind::kRange);
  Sensor wide = Sensor::Bearing({0, 0});
  wide.field_of_view = 10.0;  // more than a full turn: omnidirectional, valid
  wide.heading = -50.0;       // any finite heading
  EXPECT_TRUE(wide.IsValid(&why)) << why;
}

TEST(SensorIsValidTest, NamesTheBadField) {
  struct Case {
    void (*spoil)(Sensor&);
    const char* field;
  };
  const Case cases[] = {
      {[](Sensor& s) { s.position.x() = kNan; }, "position:"},
      {[](Sensor& s) { s.position.y() = -kInf; }, "position:"},
      {[](Sensor& s) { s.heading = kInf; }, "heading:"},
      {[](Sensor& s) { s.heading = kNan; }, "heading:"},
      {[](Sensor& s) { s.field_of_view = 0.0; }, "field_of_view:"},
      {[](Sensor& s) { s.field_of_view = -1.0; }, "field_of_view:"},
      {[](Sensor& s) { s.field_of_view = kNan; }, "field_of_view:"},
      {[](Sensor& s) { s.field_of_view = kInf; }, "field_of_view:"},
      {[](Sensor& s) { s.max_range = 0.0; }, "max_range:"},
      {[](Sensor& s) { s.max_range = -3.0; }, "max_range:"},
      {[](Sensor& s) { s.max_range = kNan; }, "max_range:"},
      {[](Sensor& s) { s.sigma = 0.0; }, "sigma:"},
      {[](Sensor& s) { s.sigma = -1.0; }, "sigma:"},
      {[](Sensor& s) { s.sigma = kNan; }, "sigma:"},
      {[](Sensor& s) { s.sigma = kInf; }, "sigma:"},
  };
  for (const SensorKind kind : {SensorKind::kBearing, SensorKind::kRange}) {
    for (const Case& c : cases) {
      Sensor sensor =
          kind == SensorKind::kBearing ? Sensor::Bearing({0, 0}) : Sensor::Range({0, 0});
      c.spoil(sensor);
      std::string why;
      EXPECT_FALSE(sensor.IsValid(&why)) << c.field;
      EXPECT_EQ(why.rfind(c.field, 0), 0u) << "got \"" << why << "\", want " << c.field;
      EXPECT_FALSE(sensor.IsValid(nullptr));
    }
  }
}

TEST(SensorKindNameTest, Names) {
  EXPECT_STREQ(SensorKindName(SensorKind::kBearing), "bearing");
  EXPECT_STREQ(SensorKindName(SensorKind::kRange), "range");
}

TEST(SceneIsValidTest, EmptyAndGoodScenesAreValid) {
  std::string why;
  EXPECT_TRUE(Scene{}.IsValid(&why)) << why;
  Scene scene;
  scene.sensors = {Sensor::Bearing({0, 0}), Sensor::Range({1, 0})};
  scene.occluders = {Segment{{0, 1}, {1, 1}}, Disc{{5, 5}, 1.0}, Polygon{{{0, 0}, {1, 0}, {0, 1}}}};
  EXPECT_TRUE(scene.IsValid(&why)) << why;
  EXPECT_TRUE(scene.IsValid(nullptr));
}

TEST(SceneIsValidTest, ReportsTheFirstOffenderWithItsIndex) {
  Scene scene;
  scene.sensors = {Sensor::Bearing({0, 0}), Sensor::Range({1, 0}), Sensor::Bearing({2, 0})};
  scene.occluders = {Segment{{0, 1}, {1, 1}}, Disc{{5, 5}, 1.0}};
  std::string why;

  scene.occluders[1] = Disc{{5, 5}, -1.0};
  EXPECT_FALSE(scene.IsValid(&why));
  EXPECT_EQ(why, "occluder 1: disc: radius must be finite and >= 0");

  scene.sensors[2].sigma = 0.0;  // sensors are checked before occluders
  EXPECT_FALSE(scene.IsValid(&why));
  EXPECT_EQ(why, "sensor 2: sigma: must be finite and > 0");

  scene.sensors[1].position.x() = kNan;  // the lowest index wins
  EXPECT_FALSE(scene.IsValid(&why));
  EXPECT_EQ(why, "sensor 1: position: must be finite");
  EXPECT_FALSE(scene.IsValid(nullptr));

  Scene polygons;
  polygons.occluders = {Disc{{0, 0}, 1.0}, Polygon{{{0, 0}, {1, 1}}}};
  EXPECT_FALSE(polygons.IsValid(&why));
  EXPECT_EQ(why, "occluder 1: polygon: needs at least 3 vertices");

  Scene fov;
  fov.sensors = {Sensor::Bearing({0, 0})};
  fov.sensors[0].field_of_view = 0.0;
  EXPECT_FALSE(fov.IsValid(&why));
  EXPECT_EQ(why.rfind("sensor 0: field_of_view:", 0), 0u) << why;
}

// ---------------------------------------------------------------------------
// TargetBelief::IsValid.

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(TargetBeliefIsValidTest, GoodBeliefs) {
  std::string why;
  TargetBelief belief;
  belief.mean = {3, 4};
  EXPECT_TRUE(belief.IsValid(&why)) << why;  // no covariance, no particles
  belief.covariance = Mat2::Identity() * 0.25;
  EXPECT_TRUE(belief.IsValid(&why)) << why;
  belief.covariance = Mat2::Zero();  // a point mass is PSD
  EXPECT_TRUE(belief.IsValid(&why)) << why;
  *belief.covariance << 1, 1, 1, 1;  // singular: eigenvalues 0 and 2
  EXPECT_TRUE(belief.IsValid(&why)) << why;
  *belief.covariance << 2, 0.5, 0.5 + 1e-12, 1;  // asymmetric only by rounding
  EXPECT_TRUE(belief.IsValid(&why)) << why;
  belief.particles.resize(2, 3);
  belief.particles << 0, 1, 2, 3, 4, 5;
  belief.weights.resize(3);
  belief.weights << 0.5, 0.5, 0.0;
  EXPECT_TRUE(belief.IsValid(&why)) << why;
  EXPECT_TRUE(belief.has_particles());
  EXPECT_TRUE(belief.IsValid(nullptr));
}

TEST(TargetBeliefIsValidTest, NonFiniteMean) {
  TargetBelief belief;
  belief.mean = {kNan, 0};
  std::string why;
  EXPECT_FALSE(belief.IsValid(&why));
  EXPECT_TRUE(Contains(why, "finite")) << why;
  belief.mean = {0, kInf};
  EXPECT_FALSE(belief.IsValid(nullptr));
}

TEST(TargetBeliefIsValidTest, NonSymmetricCovariance) {
  TargetBelief belief;
  belief.covariance = Mat2();
  *belief.covariance << 1, 0.5, 0, 1;
  std::string why;
  EXPECT_FALSE(belief.IsValid(&why));
  EXPECT_EQ(why, "covariance: must be symmetric");
}

TEST(TargetBeliefIsValidTest, NonPsdCovariance) {
  TargetBelief belief;
  belief.covariance = Mat2();
  // Symmetric, eigenvalues 1 +- 2 = -1 and 3.
  *belief.covariance << 1, 2, 2, 1;
  std::string why;
  EXPECT_FALSE(belief.IsValid(&why));
  EXPECT_TRUE(Contains(why, "covariance: must be positive semi-definite")) << why;
  EXPECT_TRUE(Contains(why, "-1")) << why;  // the offending eigenvalue
  *belief.covariance << -1, 0, 0, 1;
  EXPECT_FALSE(belief.IsValid(&why));
  EXPECT_TRUE(Contains(why, "positive semi-definite")) << why;
  *belief.covariance << 1, 0, 0, -1e-3;
  EXPECT_FALSE(belief.IsValid(&why));
}

TEST(TargetBeliefIsValidTest, NonFiniteCovariance) {
  TargetBelief belief;
  belief.covariance = Mat2::Identity();
  (*belief.covariance)(1, 1) = kNan;
  std::string why;
  EXPECT_FALSE(belief.IsValid(&why));
  EXPECT_EQ(why, "covariance: must be finite");
  (*belief.covariance)(1, 1) = kInf;
  EXPECT_FALSE(belief.IsValid(&why));
  EXPECT_EQ(why, "covariance: must be finite");
}

TEST(TargetBeliefIsValidTest, MismatchedParticles) {
  TargetBelief belief;
  belief.particles = Eigen::Matrix2Xd::Zero(2, 3);
  belief.weights = Eigen::VectorXd::Constant(2, 0.5);
  std::string why;
  EXPECT_FALSE(belief.IsValid(&why));
  EXPECT_TRUE(Contains(why, "particles:")) << why;
  // Weights without particles.
  belief.particles.resize(2, 0);
  EXPECT_FALSE(belief.IsValid(&why));
  EXPECT_TRUE(Contains(why, "particles:")) << why;
}

TEST(TargetBeliefIsValidTest, BadParticleValues) {
  TargetBelief belief;
  belief.particles = Eigen::Matrix2Xd::Zero(2, 2);
  belief.weights = Eigen::VectorXd::Constant(2, 0.5);
  std::string why;
  ASSERT_TRUE(belief.IsValid(&why)) << why;
  belief.particles(1, 1) = kNan;
  EXPECT_FALSE(belief.IsValid(&why));
  EXPECT_TRUE(Contains(why, "particles:")) << why;
  belief.particles(1, 1) = 0;
  belief.weights(0) = kInf;
  EXPECT_FALSE(belief.IsValid(&why));
  belief.weights << 1.5, -0.5;
  EXPECT_FALSE(belief.IsValid(&why));
  EXPECT_TRUE(Contains(why, "weights:")) << why;
}

}  // namespace
}  // namespace foa
