// The city-density scene of the scale benchmarks: N bearing cameras (120
// degree fields of view, 80 m deep, sigma 1 degree, random headings) and
// N / 4 targets uniform on a square of 500 m^2 per camera, the density of
// scenarios/city.yaml (8,000 cameras on a 2 km square), with a building (a
// 10-30 m square) per 40 cameras. Each belief is a target's position with a
// 2 m standard deviation, the city scenario's initial spread, so covariance
// metrics rate it as the demo's first step does.
//
//   const foa::bench::CityScene city = foa::bench::MakeCityScene(8000, /*seed=*/1);
//   foa::CandidateSet candidates = foa::ValidTrackBuilder().Build(city.scene, city.beliefs,
//   metric);
//
// Warnings:
//  1. Cameras and buildings are uniform, not on the demo's jittered grid: a
//     camera may stand inside a building, and then sees nothing.
#pragma once

#include <cstdint>
#include <vector>

#include "foa/scene.h"
#include "foa/target_belief.h"

namespace foa::bench {

struct CityScene {
  Scene scene;
  std::vector<TargetBelief> beliefs;
  double side = 0.0;  // of the square, m
};

// `cameras` >= 4; the same seed gives the same scene.
CityScene MakeCityScene(int cameras, std::uint64_t seed);

}  // namespace foa::bench
