#include "runs/city_scene.h"

#include <cmath>
#include <random>

#include "foa/geometry.h"
#include "foa/testing/random_instances.h"

namespace foa::bench {

CityScene MakeCityScene(int cameras, std::uint64_t seed) {
  constexpr double kSquareMetresPerCamera = 500.0;
  constexpr double kBeliefSigma = 2.0;  // m
  std::mt19937_64 rng(seed);
  CityScene city;
  city.side = std::sqrt(kSquareMetresPerCamera * cameras);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * testing::Uniform01(rng); };
  for (int i = 0; i < cameras; ++i) {
    Sensor camera = Sensor::Bearing({uniform(0, city.side), uniform(0, city.side)});
    camera.heading = uniform(-kPi, kPi);
    camera.field_of_view = kTwoPi / 3;
    camera.max_range = 80.0;
    city.scene.sensors.push_back(camera);
  }
  for (int i = 0; i < cameras / 40; ++i) {
    const Vec2 corner(uniform(0, city.side), uniform(0, city.side));
    const double w = uniform(10, 30), h = uniform(10, 30);
    city.scene.occluders.push_back(
        Polygon{{corner, corner + Vec2(w, 0), corner + Vec2(w, h), corner + Vec2(0, h)}});
  }
  for (int k = 0; k < cameras / 4; ++k) {
    TargetBelief belief;
    belief.mean = Vec2(uniform(0, city.side), uniform(0, city.side));
    belief.covariance = Mat2::Identity() * (kBeliefSigma * kBeliefSigma);
    city.beliefs.push_back(std::move(belief));
  }
  return city;
}

}  // namespace foa::bench
