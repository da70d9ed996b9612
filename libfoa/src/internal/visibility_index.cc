#include "internal/visibility_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>

namespace foa::internal {
namespace {

// An occluder whose box meets more cells than this is tested on every
// sight instead of being entered in every cell (a building the size of the
// scene would otherwise fill the grid).
constexpr long long kMaxCellsPerOccluder = 64;

// Widens [lo, hi] by a relative 1e-9 of its magnitude (warning 2).
void Widen(Vec2* lo, Vec2* hi) {
  const double margin =
      1e-9 * std::max({1.0, lo->cwiseAbs().maxCoeff(), hi->cwiseAbs().maxCoeff()});
  *lo -= Vec2::Constant(margin);
  *hi += Vec2::Constant(margin);
}

// The cell of coordinate x on an axis of `count` cells from `origin`,
// clamped to [0, count - 1] (NaN to 0).
int CellOf(double x, double origin, double cell, int count) {
  const double c = std::floor((x - origin) / cell);
  if (!(c > 0)) return 0;
  return c >= count - 1 ? count - 1 : static_cast<int>(c);
}

}  // namespace

VisibilityIndex::Grid VisibilityIndex::MakeGrid(const std::vector<Box>& boxes,
                                                const std::vector<int>& ids, double cell) {
  Grid grid;
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (int id : ids) {
    lo = lo.cwiseMin(boxes[id].lo);
    hi = hi.cwiseMax(boxes[id].hi);
  }
  if (ids.empty()) lo = hi = Vec2::Zero();
  const Vec2 extent = hi - lo;
  // Warning 1: at most 4 cells an item, and 16 more.
  const double max_cells = 4.0 * static_cast<double>(ids.size()) + 16.0;
  double cols = std::floor(extent.x() / cell) + 1;
  double rows = std::floor(extent.y() / cell) + 1;
  if (cols * rows > max_cells) {
    cell = std::max(cell, std::max(extent.x(), extent.y()) / std::floor(std::sqrt(max_cells)));
    cell *= 1 + 1e-12;  // floor(extent / cell) + 1 cells then fit
    cols = std::floor(extent.x() / cell) + 1;
    rows = std::floor(extent.y() / cell) + 1;
  }
  grid.origin = lo;
  grid.cell = cell;
  grid.cols = static_cast<int>(cols);
  grid.rows = static_cast<int>(rows);
  // Counting sort of the (cell, item) entries into compressed rows.
  grid.start.assign(static_cast<std::size_t>(grid.cols) * grid.rows + 1, 0);
  auto for_each_cell = [&](const Box& box, auto visit) {
    const int x0 = CellOf(box.lo.x(), lo.x(), cell, grid.cols);
    const int x1 = CellOf(box.hi.x(), lo.x(), cell, grid.cols);
    const int y0 = CellOf(box.lo.y(), lo.y(), cell, grid.rows);
    const int y1 = CellOf(box.hi.y(), lo.y(), cell, grid.rows);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) visit(static_cast<std::size_t>(y) * grid.cols + x);
    }
  };
  for (int id : ids) for_each_cell(boxes[id], [&](std::size_t c) { ++grid.start[c + 1]; });
  for (std::size_t c = 1; c < grid.start.size(); ++c) grid.start[c] += grid.start[c - 1];
  grid.items.resize(grid.start.back());
  std::vector<int> next(grid.start.begin(), grid.start.end() - 1);
  for (int id : ids) for_each_cell(boxes[id], [&](std::size_t c) { grid.items[next[c]++] = id; });
  return grid;
}

template <typename Visit>
void VisibilityIndex::ForEachInBox(const Grid& grid, const Box& box, Visit visit) {
  const Vec2 end = grid.origin + grid.cell * Vec2(grid.cols, grid.rows);
  if ((box.hi.array() < grid.origin.array()).any() || (box.lo.array() > end.array()).any()) {
    return;
  }
  const int x0 = CellOf(box.lo.x(), grid.origin.x(), grid.cell, grid.cols);
  const int x1 = CellOf(box.hi.x(), grid.origin.x(), grid.cell, grid.cols);
  const int y0 = CellOf(box.lo.y(), grid.origin.y(), grid.cell, grid.rows);
  const int y1 = CellOf(box.hi.y(), grid.origin.y(), grid.cell, grid.rows);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * grid.cols + x;
      for (int k = grid.start[c]; k < grid.start[c + 1]; ++k) visit(k);
    }
  }
}

VisibilityIndex::VisibilityIndex(const Scene& scene) : scene_(scene) {
  std::vector<Box> sensor_boxes(scene.sensors.size());
  std::vector<int> limited;
  for (int s = 0; s < scene.num_sensors(); ++s) {
    const Sensor& sensor = scene.sensors[s];
    sensor_boxes[s] = {sensor.position, sensor.position};
    if (std::isfinite(sensor.max_range)) {
      limited.push_back(s);
      range_ = std::max(range_, sensor.max_range);
    } else {
      unlimited_.push_back(s);
    }
  }
  // A grid needs a finite, positive cell over a finite extent.
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
  if (!limited.empty()) {
    lo = hi = scene.sensors[limited[0]].position;
    for (int s : limited) {
      lo = lo.cwiseMin(scene.sensors[s].position);
      hi = hi.cwiseMax(scene.sensors[s].position);
    }
  }
  indexed_ = !limited.empty() && range_ > 0 && std::isfinite(range_) && (hi - lo).allFinite();
  if (!indexed_) return;
  sensors_ = MakeGrid(sensor_boxes, limited, range_);
  cones_.reserve(sensors_.items.size());
  for (int s : sensors_.items) {
    const Sensor& sensor = scene.sensors[s];
    Cone cone{.position = sensor.position,
              .max_range = sensor.max_range,
              .axis = Vec2(std::cos(sensor.heading), std::sin(sensor.heading))};
    cone.limited = sensor.kind == SensorKind::kBearing && sensor.field_of_view < kTwoPi;
    if (cone.limited) cone.cos_half_fov = std::cos(0.5 * sensor.field_of_view);
    cones_.push_back(cone);
  }

  occluder_boxes_.resize(scene.occluders.size());
  for (std::size_t o = 0; o < scene.occluders.size(); ++o) {
    Box& box = occluder_boxes_[o];
    std::visit(
        [&box](const auto& shape) {
          using Shape = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<Shape, Segment>) {
            box = {shape.from.cwiseMin(shape.to), shape.from.cwiseMax(shape.to)};
          } else if constexpr (std::is_same_v<Shape, Polygon>) {
            box = {shape.vertices[0], shape.vertices[0]};
            for (const Vec2& v : shape.vertices) box = {box.lo.cwiseMin(v), box.hi.cwiseMax(v)};
          } else {
            box = {shape.center - Vec2::Constant(shape.radius),
                   shape.center + Vec2::Constant(shape.radius)};
          }
        },
        scene.occluders[o]);
    Widen(&box.lo, &box.hi);
  }
  // Occluders in the sensors' cells; the few that span many cells, or whose
  // box is not finite, are tested on every sight.
  std::vector<int> gridded;
  for (int o = 0; o < static_cast<int>(occluder_boxes_.size()); ++o) {
    const Vec2 size = occluder_boxes_[o].hi - occluder_boxes_[o].lo;
    const double cells =
        (std::floor(size.x() / sensors_.cell) + 2) * (std::floor(size.y() / sensors_.cell) + 2);
    if (size.allFinite() && cells <= kMaxCellsPerOccluder) {
      gridded.push_back(o);
    } else {
      everywhere_.push_back(o);
    }
  }
  occluders_ = MakeGrid(occluder_boxes_, gridded, sensors_.cell);
}

bool VisibilityIndex::Blocked(const Vec2& eye, const Vec2& point, Scratch* scratch) const {
  for (int o : everywhere_) {
    if (BlocksSight(scene_.occluders[o], eye, point)) return true;
  }
  if (occluders_.items.empty()) return false;
  if (scratch->occluder_stamp.size() != scene_.occluders.size() || ++scratch->query == 0) {
    scratch->occluder_stamp.assign(scene_.occluders.size(), 0);
    scratch->query = 1;
  }
  Box sight{eye.cwiseMin(point), eye.cwiseMax(point)};
  Widen(&sight.lo, &sight.hi);
  bool blocked = false;
  ForEachInBox(occluders_, sight, [&](int k) {
    const int o = occluders_.items[k];
    if (blocked || scratch->occluder_stamp[o] == scratch->query) return;
    scratch->occluder_stamp[o] = scratch->query;
    const Box& box = occluder_boxes_[o];
    const bool meets =
        (box.lo.array() <= sight.hi.array()).all() && (box.hi.array() >= sight.lo.array()).all();
    blocked = meets && BlocksSight(scene_.occluders[o], eye, point);
  });
  return blocked;
}

void VisibilityIndex::SensorsSeeing(const Vec2& point, std::vector<int>* sensors,
                                    Scratch* scratch) const {
  sensors->clear();
  if (!indexed_ || !point.allFinite()) {
    for (int s = 0; s < scene_.num_sensors(); ++s) {
      if (scene_.Sees(s, point)) sensors->push_back(s);
    }
    return;
  }
  Box reach{point - Vec2::Constant(range_), point + Vec2::Constant(range_)};
  Widen(&reach.lo, &reach.hi);  // a sensor at exactly R is in reach whatever the rounding
  // The sight is tested from the cone's copy of the sensor's position: the
  // cones lie in cell order, so a target's neighbours are near in memory,
  // where the scene's sensors are in the caller's order (a cache miss each
  // at 10^5 cameras).
  ForEachInBox(sensors_, reach, [&](int k) {
    if (InView(k, point) && !Blocked(cones_[k].position, point, scratch)) {
      sensors->push_back(sensors_.items[k]);
    }
  });
  for (int s : unlimited_) {
    if (scene_.InView(s, point) && !Blocked(scene_.sensors[s].position, point, scratch)) {
      sensors->push_back(s);
    }
  }
  std::sort(sensors->begin(), sensors->end());
}

bool VisibilityIndex::InView(int k, const Vec2& point) const {
  // Scene::InView's tests in its order: the range, then the angle off the
  // heading, |off axis| <= fov / 2, as cos(off axis) >= cos(fov / 2) (cos
  // falls on [0, pi]). The cosine here and Scene::InView's arctangent are
  // each within about 1e-15 of the truth, so outside the margin both agree
  // with it; inside, Scene::InView decides.
  constexpr double kMargin = 1e-12;
  const Cone& cone = cones_[k];
  const Vec2 offset = point - cone.position;
  const double distance = offset.norm();
  if (distance > cone.max_range) return false;
  if (!cone.limited || distance == 0) return true;
  const double cosine = offset.dot(cone.axis) / distance;
  if (cosine > cone.cos_half_fov + kMargin) return true;
  if (cosine < cone.cos_half_fov - kMargin) return false;
  return scene_.InView(sensors_.items[k], point);
}

std::vector<int> VisibilityIndex::GridOrder(std::span<const Vec2> points) const {
  const int count = static_cast<int>(points.size());
  std::vector<int> order(count);
  if (!indexed_) {
    for (int i = 0; i < count; ++i) order[i] = i;
    return order;
  }
  // A counting sort by cell.
  const Grid& grid = sensors_;
  std::vector<int> cell_of(count);
  std::vector<int> start(static_cast<std::size_t>(grid.cols) * grid.rows + 1, 0);
  for (int i = 0; i < count; ++i) {
    const int x = CellOf(points[i].x(), grid.origin.x(), grid.cell, grid.cols);
    const int y = CellOf(points[i].y(), grid.origin.y(), grid.cell, grid.rows);
    cell_of[i] = y * grid.cols + x;
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  for (int i = 0; i < count; ++i) order[start[cell_of[i]]++] = i;
  return order;
}

}  // namespace foa::internal
