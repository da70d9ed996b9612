// The pieces the geometric assigners share: the candidate lookup of their
// triples, the preconditions' messages, the sort timing.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "foa/plugins/geometric/precondition.h"
#include "foa/plugins/geometric/sensor_triple.h"

namespace foa::plugins {
namespace {

TEST(CandidateIdsOfTest, FindsTriplesInEitherSensorOrderAndSkipsTheMissing) {
  // Candidates: id 0 = (0, 1 | t0), id 1 = (2, 3 | t1), id 2 = (1, 3 | t0).
  const CandidateSet candidates(4, 2, {{0, 1, 0, 0.5}, {2, 3, 1, 0.25}, {1, 3, 0, 1.0}});
  const std::vector<SensorTriple> triples = {{3, 2, 1}, {0, 2, 0}, {1, 0, 0}};
  // (3, 2 | t1) is id 1; (0, 2 | t0) is not a candidate; (1, 0 | t0) is id 0.
  EXPECT_EQ(CandidateIdsOf(candidates, triples), (std::vector<int>{1, 0}));
  EXPECT_TRUE(CandidateIdsOf(candidates, std::vector<SensorTriple>{}).empty());
}

TEST(PreconditionTest, ShortNumbersHaveThreeDigitsAndShortExponents) {
  EXPECT_EQ(ShortNumber(0.31), "0.31");
  EXPECT_EQ(ShortNumber(1e-6), "1e-6");
  EXPECT_EQ(ShortNumber(2500.0), "2.5e+3");
  EXPECT_EQ(ShortNumber(1.23456), "1.23");
  EXPECT_EQ(ShortNumber(1e-20), "1e-20");
  EXPECT_EQ(ShortNumber(10.0), "10");
}

TEST(PreconditionTest, SensorKindsNameTheFirstOffender) {
  Scene scene;
  scene.sensors = {Sensor::Range({0, 0}), Sensor::Range({1, 0}), Sensor::Bearing({2, 0})};
  EXPECT_EQ(CheckSensorKinds(scene, SensorKind::kRange, "circle-1.42"),
            "circle-1.42 needs range sensors: sensor 2 is a bearing sensor");
  EXPECT_EQ(CheckSensorKinds(scene, SensorKind::kBearing, "line-2approx"),
            "line-2approx needs bearing sensors: sensor 0 is a range sensor");
  scene.sensors.pop_back();
  EXPECT_FALSE(CheckSensorKinds(scene, SensorKind::kRange, "circle-1.42").has_value());
}

TEST(PreconditionTest, FailPreconditionSetsTheStatusAndReturnsNoTracks) {
  AssignmentResult result;
  EXPECT_TRUE(FailPrecondition("needs something", &result).empty());
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_EQ(result.message, "needs something");
}

}  // namespace
}  // namespace foa::plugins
