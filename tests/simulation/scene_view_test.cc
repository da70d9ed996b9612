// The scene view (foa/simulation/scene_view.h): when a scene is shown whole,
// and which window, sensors, targets and tracks a large one shows, on the
// hand-laid city of city_scene.h and against a brute-force busiest target.
#include "foa/simulation/scene_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "city_scene.h"

namespace foa::simulation {
namespace {

// B = [-100, 2100]^2, so the window's side is 2200 sqrt(120 / 3200) =
// 426.009 m, half of it 213.005 m.
const double kHalfSide = 1100.0 * std::sqrt(120.0 / 3200.0);

SceneView CityView(const CityScene& city) {
  return ChooseSceneView(city.scene, city.snapshot.region, city.snapshot.true_positions,
                         city.snapshot.tracks, city.snapshot.view);
}

TEST(SceneViewTest, AtMostTheThresholdTheSceneIsWhole) {
  CityScene city;
  city.scene.sensors.resize(500);  // columns 0 to 6, all inside the region
  const SceneView whole = CityView(city);
  EXPECT_FALSE(whole.windowed);
  EXPECT_EQ(whole.scene_low, Vec2(-100, -100));
  EXPECT_EQ(whole.scene_high, Vec2(2100, 2100));
  EXPECT_EQ(whole.low, whole.scene_low);
  EXPECT_EQ(whole.high, whole.scene_high);
  EXPECT_EQ(whole.sensors.size(), 500u);
  EXPECT_EQ(whole.sensors.back(), 499);
  EXPECT_EQ(whole.wedge_sensors, whole.sensors);
  EXPECT_EQ(whole.targets.size(), 21u);
  EXPECT_EQ(whole.tracks, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(whole.max_particles, 500);

  city.scene.sensors.resize(501);
  EXPECT_TRUE(CityView(city).windowed);
}

TEST(SceneViewTest, TheCityWindowHoldsTheClusterAndItsCameras) {
  const CityScene city;
  const SceneView view = CityView(city);
  ASSERT_TRUE(view.windowed);
  // Each cluster target has the other four within 20 m; a lone target's
  // nearest neighbour is 238 m away on some axis (> 213 m): none but itself.
  EXPECT_EQ(view.busiest_target, 16);
  EXPECT_EQ(view.busiest_count, 5);
  EXPECT_NEAR(view.low.x(), 912 - kHalfSide, 1e-9);
  EXPECT_NEAR(view.low.y(), 1410 - kHalfSide, 1e-9);
  EXPECT_NEAR(view.high.x(), 912 + kHalfSide, 1e-9);
  EXPECT_NEAR(view.high.y(), 1410 + kHalfSide, 1e-9);
  // [699.0, 1125.0] x [1197.0, 1623.0]: no lone target (x 650 or 1150,
  // y 1150 or 1650), the whole cluster.
  EXPECT_EQ(view.targets, (std::vector<int>{16, 17, 18, 19, 20}));
  // Cameras x = 700 to 975 (columns 28 to 39) by y = 1200 to 1600 (rows 48
  // to 64): 12 x 17 = 204.
  std::vector<int> cameras;
  for (int column = 28; column < 40; ++column) {
    for (int row = 48; row <= 64; ++row) cameras.push_back(80 * column + row);
  }
  EXPECT_EQ(view.sensors, cameras);
  EXPECT_EQ(view.tracks, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(view.wedge_sensors,
            (std::vector<int>{2856, 2857, 2858, 2859, 2860, 2936, 2937, 2938, 2939, 2940}));
  EXPECT_EQ(view.max_particles, 50);
}

TEST(SceneViewTest, TheBusiestTargetIsTheBruteForceOne) {
  CityScene city;
  city.snapshot.tracks.clear();
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(0.0, 2000.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Vec2> targets(300 + 100 * trial);
    for (Vec2& target : targets) target = Vec2(coordinate(random), coordinate(random));
    int best = -1, best_count = 0;  // most targets within half a side on both axes
    for (std::size_t i = 0; i < targets.size(); ++i) {
      int count = 0;
      for (const Vec2& other : targets) {
        count += (other - targets[i]).cwiseAbs().maxCoeff() <= kHalfSide;
      }
      if (count > best_count) best = static_cast<int>(i), best_count = count;
    }
    const SceneView view = ChooseSceneView(city.scene, city.snapshot.region, targets, {});
    EXPECT_EQ(view.busiest_target, best) << "trial " << trial;
    EXPECT_EQ(view.busiest_count, best_count) << "trial " << trial;
    EXPECT_EQ(view.targets.size(), static_cast<std::size_t>(best_count)) << "trial " << trial;
  }
}

TEST(SceneViewTest, WithoutFiniteTargetsTheWindowIsCentredOnTheScene) {
  CityScene city;
  const double nan = std::nan("");
  const SceneView view =
      ChooseSceneView(city.scene, city.snapshot.region, {Vec2(nan, 0), Vec2(0, nan)}, {});
  ASSERT_TRUE(view.windowed);
  EXPECT_EQ(view.busiest_target, -1);
  EXPECT_NEAR(view.low.x(), 1000 - kHalfSide, 1e-9);
  EXPECT_NEAR(view.high.y(), 1000 + kHalfSide, 1e-9);
  EXPECT_TRUE(view.targets.empty());
}

}  // namespace
}  // namespace foa::simulation
