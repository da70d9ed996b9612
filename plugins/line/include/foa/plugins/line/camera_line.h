// CameraLine: the cameras of a scene as points on one line — the
// precondition of every cameras-on-a-line assigner (paper 3.2) — with each
// camera's position along the line and each target's depth Z, its distance
// to the line.
//
// The line is any line of the plane, not just the x-axis: the one through
// the two extreme cameras (found in O(S): the camera farthest from camera 0,
// then the camera farthest from that one). The cameras are collinear when
// every one is within kGeometryTolerance of the extent |AB| of that line.
// When they are not, the message blames the camera farthest off the line
// that most cameras lie on (tried through the extremes and the cameras
// farthest off AB), so a misplaced extreme camera is named, not the
// collinear ones that look off a line through it.
//
//   std::string why;
//   std::optional<foa::plugins::CameraLine> line =
//       foa::plugins::FitCameraLine(scene, beliefs, "line-2approx", &why);
//   if (!line) { ... }   // why: "line-2approx needs collinear cameras: sensor 7 is 0.31 m
//                        //  off the line through sensors 0 and 9 (tolerance 1e-6 of the extent)"
//   // line->positions[s]: sensor s along the line, m; line->depths[k]: target k's Z, m.
//
// AssignOnCameraLine() is the whole Assign() of a line assigner but its
// pairing rule: fit the line, run the rule on the positions and depths,
// return the candidate ids of the triples.
//
// Warnings:
//  1. Every sensor of the scene must be a bearing sensor (a camera); a range
//     sensor fails the precondition rather than being silently left out.
//  2. Fewer than two cameras, or all at one point, fit trivially (the
//     direction is then +x): there is no pair of finite error to assign.
//  3. The line assigners' guarantees are for the paper's error Z / b
//     ("stereo-z-over-b"). They choose by that geometry whatever metric rated
//     the candidates; the reported errors are the candidates' own.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "foa/assigner.h"
#include "foa/geometry.h"
#include "foa/plugins/geometric/precondition.h"
#include "foa/plugins/geometric/sensor_triple.h"
#include "foa/scene.h"
#include "foa/target_belief.h"

namespace foa::plugins {

struct CameraLine {
  Vec2 origin = Vec2::Zero();      // the extreme camera A, m
  Vec2 direction = Vec2::UnitX();  // unit vector from A towards B
  double extent = 0.0;             // |AB|, m
  int first_sensor = 0;            // A and B, by sensor index
  int last_sensor = 0;
  // Per scene sensor: its coordinate along the line from A, m.
  std::vector<double> positions;
  // Per target (belief): its distance to the line, m.
  std::vector<double> depths;
};

// The cameras' line, or nullopt with "<assigner> needs ..." in *why: a
// sensor that is not a camera, or the camera farthest off the line when that
// is more than tolerance * extent.
std::optional<CameraLine> FitCameraLine(const Scene& scene, std::span<const TargetBelief> beliefs,
                                        std::string_view assigner, std::string* why,
                                        double tolerance = kGeometryTolerance);

// A line assigner's pairing rule: the triples (sensor indices, target
// indices) for the fitted line, or, when the instance fails a further
// precondition of the rule, FailPrecondition(...)'s empty answer.
using LineRule =
    std::function<std::vector<SensorTriple>(const CameraLine& line, AssignmentResult* result)>;

// Assign() of a line assigner named `assigner`: FitCameraLine (a failure is
// kPreconditionFailed), `rule`, then CandidateIdsOf. problem.scene must be
// set (the base class checks traits().needs_scene).
std::vector<int> AssignOnCameraLine(std::string_view assigner, const AssignmentProblem& problem,
                                    AssignmentResult* result, const LineRule& rule);

}  // namespace foa::plugins
