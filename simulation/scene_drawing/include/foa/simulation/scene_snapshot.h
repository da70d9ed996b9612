// A scene snapshot: the picture of one step of a run, like the paper's
// Fig. 14 (left) — cameras with their fields of view, occluders, targets
// with their particle clouds, and a line from each sensor of an assigned
// pair to its target — drawn with cairo into PNG or SVG bytes on the chart
// kit's Canvas (canvas.h), with its axes, title and legend.
//
//   foa::simulation::SceneSnapshot snapshot;
//   snapshot.title = "2-local, step 200";
//   snapshot.scene = &scene;
//   snapshot.region = foa::simulation::Region::Box({0, 0}, {100, 100});
//   snapshot.true_positions = truth;                 // one per target
//   snapshot.beliefs = beliefs;
//   snapshot.tracks = {{0, 3, 0}, {1, 2, 1}};       // sensors 0 and 3 watch target 0, ...
//   std::string png = foa::simulation::RenderSceneSnapshot(snapshot,
//                                                          foa::simulation::ImageFormat::kPng);
//
// Warnings:
//  1. Rendering failures (cairo out of memory, a size cairo cannot hold,
//     text that is not UTF-8) throw std::runtime_error with cairo's status
//     string. A size below 100, a null scene or a track naming a missing
//     sensor or target is a programming error (FOA_CHECK throws
//     foa::InvariantError).
//  2. Any finite geometry draws, at once, however far or large; non-finite
//     particles, positions and sensors are left out.
//  3. Above view.max_whole_scene_sensors sensors the picture is a window
//     (below): what lies outside it shows only as the overview's shading.
//  4. Thread-safe: each call has its own surface.
#pragma once

#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/scene.h"
#include "foa/simulation/chart_style.h"
#include "foa/simulation/image_format.h"
#include "foa/simulation/region.h"
#include "foa/simulation/scene_view.h"
#include "foa/target_belief.h"

namespace foa::simulation {

// The scene's own colours; targets take the palette's (chart_style.h).
inline constexpr Rgb kSensorColour{0.16, 0.22, 0.36};  // cameras, range sensors, their wedges
inline constexpr Rgb kOccluderColour{0.62, 0.62, 0.62};
inline constexpr Rgb kWindowColour{0.84, 0.15, 0.16};  // the window's outline in the overview

// A picture of one step of a run. Drawn, bottom to top: a grid with metre
// ticks; each camera's field of view as a lightly shaded wedge (cut at its
// maximum range, or at the drawn area's edge when the range is infinite; an
// omnidirectional camera of infinite range shades nothing) and each finite
// range as a faint circle; the occluders in grey (a segment as a thick
// line); for each track, a line from each of its two sensors to its
// target's true position (to its belief mean when true_positions is empty);
// each target's particles as dots (every k-th particle, at most 500 per
// target); the belief mean as a cross; the true position as a ringed dot;
// the sensors (a camera as a triangle pointing along its heading, a dot
// when omnidirectional; a range sensor as a square), with their indices
// when there are at most 200. Target i's particles, true position and
// track lines share palette colour i.
//
// World to picture: B is the region's bounding box, widened to hold every
// sensor no farther from it than its larger side (every sensor when the
// region is empty), then by 5% of its larger side on each side (1 m when
// that side is 0). B is scaled by s = min(plot width / B width, plot height
// / B height) pixels per metre and centred in the plot rectangle, y up:
//   u = u_c + s (x - x_c),   v = v_c - s (y - y_c),
// (u_c, v_c) the plot rectangle's centre, (x_c, y_c) B's centre. Whatever
// falls outside B is cut off: lines, polygons and discs are clipped before
// cairo sees them, so any finite geometry draws, however far or large (a
// disc of radius 1e300 fills the plot, at once).
//
// A scene of more than view.max_whole_scene_sensors sensors (500 by
// default; a city's thousands of wedges would shade the whole plot) is
// drawn through the window of ChooseSceneView (scene_view.h) instead: the
// window, a square about the busiest targets, is the drawn area, scaled and
// centred as B above. In it: the occluders; the sensors whose positions lie
// in it (labelled when at most 200); the targets whose positions lie in it,
// with at most view.window_particles particles each (50), their means and
// true positions; their tracks; and the wedges of those tracks' cameras,
// outlined in the target's colour and not shaded. The legend says how many
// sensors and targets the window holds; under it an overview of the whole
// scene B shades the sensors per cell (40 cells along B's larger side, the
// sensor colour at opacity count / the largest count) and outlines the
// window in red. Drawing holds the window's items only, so the picture's
// size does not grow with the scene.
struct SceneSnapshot {
  std::string title;
  // Cameras (with fields of view, ranges) and occluders; never null.
  const Scene* scene = nullptr;
  // With the sensors, fixes the drawn area B (above).
  Region region;
  // One per target, or empty (not drawn). Targets are indexed alike in both.
  std::vector<Vec2> true_positions;
  std::vector<TargetBelief> beliefs;  // mean and particles (weights unused)
  std::vector<SnapshotTrack> tracks;  // the assignment at this step
  // When the scene is drawn whole and what a window shows (scene_view.h).
  SceneViewOptions view;
};

std::string RenderSceneSnapshot(const SceneSnapshot& snapshot, ImageFormat format,
                                PictureSize size = {});

}  // namespace foa::simulation
