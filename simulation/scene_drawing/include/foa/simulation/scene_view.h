// A scene view: the choice of what a picture of one step shows, made apart
// from the drawing so that every picture of a scene (the scene snapshot of
// scene_snapshot.h, a replay viewer) shows the same. A scene of at most a
// few hundred sensors is shown whole, every item; a larger one (a city:
// thousands of cameras whose wedges would cover the ground) is shown as a
// square window around the busiest targets, with only the items that fall
// in it and a declared number of particles per target.
//
//   const std::vector<Vec2> positions = ...;          // one per target
//   const SceneView view = ChooseSceneView(scene, region, positions, tracks);
//   if (view.windowed) {
//     // draw view.sensors, the wedges of view.wedge_sensors, view.targets
//     // (at most view.max_particles particles each) and view.tracks inside
//     // view.low .. view.high; view.scene_low .. view.scene_high is the
//     // whole scene, for an overview.
//   }
//
// Warnings:
//  1. Non-finite positions are never chosen; a scene whose sensors or targets
//     are all non-finite still gets a valid box (1 m about the origin at
//     least).
//  2. The busiest target is found through a grid of the window's side: the
//     cost is O(T log T) plus, for each target, the targets of the 3 x 3
//     cells about it (O(T^2) only when every target stands in one window).
//  3. Thread-safe: a pure function of its arguments.
#pragma once

#include <vector>

#include "foa/geometry.h"
#include "foa/scene.h"
#include "foa/simulation/region.h"

namespace foa::simulation {

// One assigned pair: sensors a and b watch target `target`.
struct SnapshotTrack {
  int sensor_a = 0;  // indices into the scene's sensors
  int sensor_b = 0;
  int target = 0;  // an index into the target positions
};

struct SceneViewOptions {
  // Scenes with at most this many sensors are shown whole (the paper's
  // Fig. 14 pictures are 20 to 200); larger ones through a window. >= 0.
  int max_whole_scene_sensors = 500;
  // The window's side is chosen so that, at the scene's mean sensor density,
  // it holds about this many sensors (a readable picture at 900 x 700). >= 1.
  int window_sensors = 120;
  // Particles drawn per target: at most this many in a whole scene (the
  // pictures of the paper's scales) and in a window. >= 1.
  int whole_scene_particles = 500;
  int window_particles = 50;
};

struct SceneView {
  // False: the whole scene, every sensor, wedge, target and track.
  bool windowed = false;
  // The drawn box, m: the whole scene's (below) or the window.
  Vec2 low = Vec2::Zero();
  Vec2 high = Vec2::Zero();
  // The whole scene's box B: the region's bounding box, widened to hold
  // every sensor no farther from it than its larger side (every sensor when
  // the region is empty), then by 5% of its larger side on each side (1 m
  // when that side is 0).
  Vec2 scene_low = Vec2::Zero();
  Vec2 scene_high = Vec2::Zero();
  // Ascending indices of what is drawn: sensors as markers; sensors whose
  // field of view is drawn (every sensor of a whole scene; in a window the
  // sensors of the drawn tracks); targets; tracks (into the tracks given).
  std::vector<int> sensors;
  std::vector<int> wedge_sensors;
  std::vector<int> targets;
  std::vector<int> tracks;
  // Particles drawn per target, at most (ParticleStride).
  int max_particles = 500;
  // Windowed: the target the window is centred on, the one with the most
  // targets (itself included) in the window about it, the lowest index among
  // equals; -1 when there is none (the window is then centred on B).
  int busiest_target = -1;
  int busiest_count = 0;
};

// The particles shown of a cloud of `count`: every k-th, from the first,
// k = ceil(count / max_particles) (at least 1), so at most max_particles
// (>= 1), the same ones every time. The scene picture and the replay
// (replay_recorder.h) subsample alike.
long long ParticleStride(long long count, int max_particles);

// What to draw of a scene at one step. Whole when the scene has at most
// options.max_whole_scene_sensors sensors. Otherwise a square window of side
//   w = (larger side of B) sqrt(window_sensors / number of sensors)
// (at most B's larger side), centred on the busiest target's position; it
// shows the sensors and targets whose positions lie in it, the tracks of
// those targets and the wedges of their sensors.
SceneView ChooseSceneView(const Scene& scene, const Region& region,
                          const std::vector<Vec2>& target_positions,
                          const std::vector<SnapshotTrack>& tracks,
                          const SceneViewOptions& options = {});

}  // namespace foa::simulation
