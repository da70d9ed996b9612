// The scene view (scene_view.h): the whole scene's box, and for a large
// scene the window about its busiest targets.
#include "foa/simulation/scene_view.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace foa::simulation {
namespace {

bool IsFinite(const Vec2& point) { return std::isfinite(point.x()) && std::isfinite(point.y()); }

bool InBox(const Vec2& point, const Vec2& low, const Vec2& high) {
  return IsFinite(point) && (point.array() >= low.array()).all() &&
         (point.array() <= high.array()).all();
}

// The box B of scene_view.h into view->scene_low and view->scene_high.
void SceneBox(const Scene& scene, const Region& region, SceneView* view) {
  Vec2 low = region.shape == Region::Shape::kBox
                 ? region.min
                 : Vec2(region.center - Vec2::Constant(region.radius));
  Vec2 high = region.shape == Region::Shape::kBox
                  ? region.max
                  : Vec2(region.center + Vec2::Constant(region.radius));
  if (!IsFinite(low) || !IsFinite(high) || !IsFinite(Vec2(high - low))) low = high = Vec2::Zero();
  // Sensors within the region's larger side of it widen B; farther ones
  // (and all of them for an empty region) would shrink the region to a dot.
  const double reach = (high - low).maxCoeff();
  const Vec2 region_low = low, region_high = high;
  for (const Sensor& sensor : scene.sensors) {
    if (!IsFinite(sensor.position)) continue;
    const Vec2 away = (region_low - sensor.position).cwiseMax(sensor.position - region_high);
    if (reach > 0.0 && away.maxCoeff() > reach) continue;
    low = low.cwiseMin(sensor.position);
    high = high.cwiseMax(sensor.position);
  }
  const double side = (high - low).maxCoeff();
  const double margin = side > 0.0 ? 0.05 * side : 1.0;
  low -= Vec2::Constant(margin);
  high += Vec2::Constant(margin);
  if (!IsFinite(low) || !IsFinite(high) || !IsFinite(Vec2(high - low))) {
    low = Vec2::Constant(-1.0);  // sensors spread over more than a double holds
    high = Vec2::Constant(1.0);
  }
  view->scene_low = low;
  view->scene_high = high;
}

std::vector<int> AllIndices(std::size_t n) {
  std::vector<int> indices(n);
  for (std::size_t i = 0; i < n; ++i) indices[i] = static_cast<int>(i);
  return indices;
}

// The target with the most targets within half a side of it on both axes
// (the window about it), lowest index first among equals; {-1, 0} if none
// is finite. Targets are bucketed in cells of one side, so a target's
// window meets only the 3 x 3 cells about its own.
std::pair<int, int> BusiestTarget(const std::vector<Vec2>& positions, const Vec2& origin,
                                  double side) {
  using Cell = std::pair<std::int64_t, std::int64_t>;
  const auto cell_of = [&](const Vec2& p) {
    // Clamped so that a target a double's width away still has a cell.
    const auto axis = [&](double coordinate) {
      return static_cast<std::int64_t>(std::clamp(std::floor(coordinate / side), -1e15, 1e15));
    };
    return Cell(axis(p.x() - origin.x()), axis(p.y() - origin.y()));
  };
  std::map<Cell, std::vector<int>> cells;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (IsFinite(positions[i])) cells[cell_of(positions[i])].push_back(static_cast<int>(i));
  }
  std::pair<int, int> best(-1, 0);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec2& p = positions[i];
    if (!IsFinite(p)) continue;
    const Cell home = cell_of(p);
    int count = 0;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto found = cells.find(Cell(home.first + dx, home.second + dy));
        if (found == cells.end()) continue;
        for (int j : found->second) {
          count += (positions[j] - p).cwiseAbs().maxCoeff() <= side / 2;
        }
      }
    }
    if (count > best.second) best = {static_cast<int>(i), count};
  }
  return best;
}

}  // namespace

long long ParticleStride(long long count, int max_particles) {
  return std::max(1LL, (count + max_particles - 1) / max_particles);
}

SceneView ChooseSceneView(const Scene& scene, const Region& region,
                          const std::vector<Vec2>& target_positions,
                          const std::vector<SnapshotTrack>& tracks,
                          const SceneViewOptions& options) {
  SceneView view;
  SceneBox(scene, region, &view);
  if (scene.num_sensors() <= options.max_whole_scene_sensors) {
    view.low = view.scene_low;
    view.high = view.scene_high;
    view.sensors = AllIndices(scene.sensors.size());
    view.wedge_sensors = view.sensors;
    view.targets = AllIndices(target_positions.size());
    view.tracks = AllIndices(tracks.size());
    view.max_particles = options.whole_scene_particles;
    return view;
  }
  view.windowed = true;
  view.max_particles = options.window_particles;
  const double scene_side = (view.scene_high - view.scene_low).maxCoeff();
  const double side =
      scene_side *
      std::min(1.0, std::sqrt(static_cast<double>(options.window_sensors) / scene.num_sensors()));
  std::tie(view.busiest_target, view.busiest_count) =
      BusiestTarget(target_positions, view.scene_low, side);
  const Vec2 centre = view.busiest_target >= 0 ? target_positions[view.busiest_target]
                                               : Vec2((view.scene_low + view.scene_high) / 2);
  view.low = centre - Vec2::Constant(side / 2);
  view.high = centre + Vec2::Constant(side / 2);

  for (int i = 0; i < scene.num_sensors(); ++i) {
    if (InBox(scene.sensors[i].position, view.low, view.high)) view.sensors.push_back(i);
  }
  std::vector<bool> shown(target_positions.size(), false);
  for (std::size_t t = 0; t < target_positions.size(); ++t) {
    shown[t] = InBox(target_positions[t], view.low, view.high);
    if (shown[t]) view.targets.push_back(static_cast<int>(t));
  }
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const SnapshotTrack& track = tracks[k];
    if (track.target < 0 || track.target >= static_cast<int>(shown.size()) ||
        !shown[track.target]) {
      continue;
    }
    view.tracks.push_back(static_cast<int>(k));
    view.wedge_sensors.push_back(track.sensor_a);
    view.wedge_sensors.push_back(track.sensor_b);
  }
  std::sort(view.wedge_sensors.begin(), view.wedge_sensors.end());
  view.wedge_sensors.erase(std::unique(view.wedge_sensors.begin(), view.wedge_sensors.end()),
                           view.wedge_sensors.end());
  return view;
}

}  // namespace foa::simulation
