// A city-size scene for the scene-view and scene-snapshot tests
// (scene_view_test.cc, scene_snapshot_test.cc), laid out so that what the
// window shows can be worked out by hand:
//
// - region [0, 2000]^2; 3,200 cameras on a 25 m lattice, x = 0, 25, ..., 975
//   (40 columns) by y = 0, 25, ..., 1975 (80 rows), camera index
//   80 column + row, each looking along +x, 120 degrees, 80 m; so the whole
//   scene's box B is [-100, 2100]^2 (5% of 2000 on each side);
// - 16 lone targets on a 500 m lattice, (150 + 500 i, 150 + 500 j), indices
//   4 i + j, and a cluster of 5 (indices 16 to 20) 10 m apart about
//   (912, 1410): (912, 1410), (922, 1410), (902, 1410), (912, 1420),
//   (912, 1400), each with 1,000 particles on a 3 m circle about it;
// - target 16 + k tracked by cameras (875, 1400 + 25 k) and (900, 1400 + 25 k)
//   for k = 0 to 4 (indices 35 * 80 + 56 + k and 36 * 80 + 56 + k);
// - one building [1000, 1050] x [1450, 1500] (in the window, right of the
//   cameras) and one [200, 250] x [200, 250] (far outside it).
#pragma once

#include <cmath>
#include <vector>

#include "foa/simulation/scene_snapshot.h"

namespace foa::simulation {

struct CityScene {
  Scene scene;
  SceneSnapshot snapshot;

  CityScene() {
    for (int column = 0; column < 40; ++column) {
      for (int row = 0; row < 80; ++row) {
        Sensor camera = Sensor::Bearing({25.0 * column, 25.0 * row});
        camera.field_of_view = 2 * kPi / 3;
        camera.max_range = 80;
        scene.sensors.push_back(camera);
      }
    }
    scene.occluders = {Polygon{{{1000, 1450}, {1050, 1450}, {1050, 1500}, {1000, 1500}}},
                       Polygon{{{200, 200}, {250, 200}, {250, 250}, {200, 250}}}};
    snapshot.title = "City";
    snapshot.scene = &scene;
    snapshot.region = Region::Box({0, 0}, {2000, 2000});
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) snapshot.true_positions.push_back({150 + 500 * i, 150 + 500 * j});
    }
    for (const Vec2& offset : {Vec2(0, 0), Vec2(10, 0), Vec2(-10, 0), Vec2(0, 10), Vec2(0, -10)}) {
      snapshot.true_positions.push_back(Vec2(912, 1410) + offset);
    }
    for (const Vec2& truth : snapshot.true_positions) {
      TargetBelief belief;
      belief.mean = truth + Vec2(1, 1);
      belief.particles.resize(2, 1000);
      for (int p = 0; p < 1000; ++p) {
        belief.particles.col(p) = truth + 3.0 * Vec2(std::cos(p), std::sin(p));
      }
      belief.weights = Eigen::VectorXd::Constant(1000, 1.0 / 1000);
      snapshot.beliefs.push_back(belief);
    }
    for (int k = 0; k < 5; ++k) {
      snapshot.tracks.push_back({35 * 80 + 56 + k, 36 * 80 + 56 + k, 16 + k});
    }
  }
};

}  // namespace foa::simulation
