// VisibilityIndex: which sensors of a scene see a point, without testing
// every sensor and every occluder. The valid-track builder asks it once per
// target; at city size (8,000 cameras of 80 m range on a 2 km square) about
// 20 sensors can see a target, where a scan tests all 8,000 and each one
// against every occluder.
//
// Two uniform grids of square cells whose side is the largest finite sensor
// range, R (Bentley and Friedman, "Data structures for range searching",
// 1979, on cell methods for fixed-radius search):
//  * the sensors of finite range, by position: a point's possible viewers
//    lie in the cells that meet the box [p - R, p + R]; sensors of infinite
//    range are always possible viewers;
//  * the occluders, by bounding box: a line of sight can only be blocked by
//    an occluder whose box meets the sight's box, so only those are tested.
// Each query then applies Scene::InView and BlocksSight exactly as
// Scene::Sees does, so the answer is Sees's, sensor by sensor. The field of
// view is tested without an arctangent: each gridded sensor's cone (its
// position, range, heading as a unit vector and the cosine of half its
// field of view) is kept in cell order beside its id, and a point whose
// off-axis cosine lies within 1e-12 of the cone's edge, where rounding
// could decide, goes to Scene::InView itself.
//
// Targets near each other ask about the same cells: GridOrder lists points
// cell by cell, the order in which a caller's queries keep those cells'
// cones in cache.
//
//   const foa::internal::VisibilityIndex index(scene);
//   foa::internal::VisibilityIndex::Scratch scratch;
//   std::vector<int> viewers;
//   index.SensorsSeeing(belief.mean, &viewers, &scratch);  // ascending ids
//
// Cost: building is O(S + O + cells) for S sensors and O occluder-cell
// entries; a query is O(cells met + possible viewers x occluders met). With
// no finite range (or a non-finite point) it is today's scan, O(S x O).
//
// Warnings:
//  1. The cell count is capped at 4 (S + O) + 16 (the cell side grows to fit),
//     so a tiny range over a huge extent cannot exhaust memory.
//  2. Boxes are widened by a relative 1e-9, so that rounding can never make
//     an occluder block a sight whose box it misses, nor a sensor see a
//     point whose reach misses it: the index only ever tests more than it
//     must.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "foa/geometry.h"
#include "foa/scene.h"

namespace foa::internal {

class VisibilityIndex {
 public:
  // Per-thread working memory of the queries.
  struct Scratch {
    std::vector<std::uint32_t> occluder_stamp;  // the last query that tested each occluder
    std::uint32_t query = 0;
  };

  // `scene` must outlive the index.
  explicit VisibilityIndex(const Scene& scene);

  // The ids s with scene.Sees(s, point), ascending, into *sensors.
  void SensorsSeeing(const Vec2& point, std::vector<int>* sensors, Scratch* scratch) const;

  // 0 .. points.size() - 1 ordered by the sensor cell of each point, row by
  // row (stable within a cell); in their own order when nothing is indexed.
  std::vector<int> GridOrder(std::span<const Vec2> points) const;

 private:
  // An axis-aligned box, [lo, hi] on both axes.
  struct Box {
    Vec2 lo;
    Vec2 hi;
  };
  // Items by cell, in compressed rows: the items of cell c are
  // items[start[c] .. start[c + 1]).
  struct Grid {
    Vec2 origin = Vec2::Zero();
    double cell = 0.0;
    int cols = 0;
    int rows = 0;
    std::vector<int> start;
    std::vector<int> items;
  };

  // A gridded sensor's reach and field of view, for InView.
  struct Cone {
    Vec2 position;
    double max_range = 0.0;
    bool limited = false;  // a camera whose field of view is less than 2 pi
    Vec2 axis;             // unit vector along the heading
    double cos_half_fov = -1.0;
  };

  static Grid MakeGrid(const std::vector<Box>& boxes, const std::vector<int>& ids, double cell);
  // Calls visit(k) for every entry k of grid.items in the cells the box meets.
  template <typename Visit>
  static void ForEachInBox(const Grid& grid, const Box& box, Visit visit);
  // Scene::InView(grid.items[k], point) for the sensor entry k.
  bool InView(int k, const Vec2& point) const;
  bool Blocked(const Vec2& eye, const Vec2& point, Scratch* scratch) const;

  const Scene& scene_;
  bool indexed_ = false;             // false: scan every sensor and occluder
  double range_ = 0.0;               // R, the largest finite sensor range
  std::vector<int> unlimited_;       // sensors of infinite range, ascending
  Grid sensors_;                     // the sensors of finite range
  std::vector<Cone> cones_;          // cones_[k]: that of sensors_.items[k]
  std::vector<Box> occluder_boxes_;  // widened (warning 2)
  Grid occluders_;                   // those of few cells
  std::vector<int> everywhere_;      // the others: tested on every sight
};

}  // namespace foa::internal
