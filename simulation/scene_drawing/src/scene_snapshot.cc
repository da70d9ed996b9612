// The scene snapshot (scene_snapshot.h), drawn on the chart kit's Canvas.
#include "foa/simulation/scene_snapshot.h"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "foa/check.h"
#include "foa/simulation/canvas.h"

namespace foa::simulation {
namespace {

constexpr double kIndexFontSize = 8.0;
constexpr std::size_t kMaxLabelledSensors = 200;
constexpr double kCaptionFontSize = 9.5;
constexpr int kOverviewCells = 40;  // heat map cells along the whole scene's larger side

// "274 m", "43.9 m": metres for the legend, at least three digits.
std::string FormatMetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof(text), metres >= 100 ? "%.0f m" : "%.3g m", metres);
  return text;
}

// Whatever a scene holds, cairo gets finite coordinates within the guard
// box G: the plot widened by its larger side all round. Points outside G are
// not drawn (the plot's clip would hide them), lines and polygons are cut
// to G first, and a disc too large for cairo_arc (whose cost grows with the
// radius in pixels) is drawn as the polygon of its arc across G. The cuts
// are computed in long double, whose range (to about 1e4932 where it is
// wider than double) holds the picture coordinates of any double, so a line
// from a camera at 1.79e308 m still ends where it should.

using Wide = long double;
using WidePoint = Eigen::Matrix<Wide, 2, 1>;

bool IsFinite(const Vec2& point) { return std::isfinite(point.x()) && std::isfinite(point.y()); }
bool IsFinite(const WidePoint& point) {
  return std::isfinite(point.x()) && std::isfinite(point.y());
}

WidePoint ToPixel(const Frame& frame, const Vec2& point) {
  const Wide x_scale = frame.pixels.width / (frame.x1 - frame.x0);
  const Wide y_scale = frame.pixels.height / (frame.y1 - frame.y0);
  return {frame.pixels.left + (Wide{point.x()} - frame.x0) * x_scale,
          frame.pixels.top + (frame.y1 - Wide{point.y()}) * y_scale};
}

Rect GuardBox(const Frame& frame) {
  const Rect& plot = frame.pixels;
  const double pad = std::max(plot.width, plot.height);
  return {plot.left - pad, plot.top - pad, plot.width + 2 * pad, plot.height + 2 * pad};
}

bool Inside(const Rect& box, const WidePoint& pixel) {
  return pixel.x() >= box.left && pixel.x() <= box.right() && pixel.y() >= box.top &&
         pixel.y() <= box.bottom();
}

// The side normal . p <= offset of a box.
struct HalfPlane {
  WidePoint normal;
  Wide offset;
  bool Contains(const WidePoint& p) const { return normal.dot(p) <= offset; }
  // Where the segment a-b, one end on each side, crosses the edge.
  WidePoint Crossing(const WidePoint& a, const WidePoint& b) const {
    const Wide t = (offset - normal.dot(a)) / normal.dot(b - a);
    return a + std::clamp(t, Wide{0}, Wide{1}) * (b - a);
  }
};

std::array<HalfPlane, 4> Sides(const Rect& box) {
  return {HalfPlane{{-1, 0}, -box.left}, HalfPlane{{1, 0}, box.right()},
          HalfPlane{{0, -1}, -box.top}, HalfPlane{{0, 1}, box.bottom()}};
}

// The part of the segment a-b inside `box`, or nothing.
std::optional<std::pair<Vec2, Vec2>> ClipSegment(WidePoint a, WidePoint b, const Rect& box) {
  if (!IsFinite(a) || !IsFinite(b)) return std::nullopt;
  for (const HalfPlane& side : Sides(box)) {
    const bool keeps_a = side.Contains(a), keeps_b = side.Contains(b);
    if (!keeps_a && !keeps_b) return std::nullopt;
    if (!keeps_a) a = side.Crossing(b, a);
    if (!keeps_b) b = side.Crossing(a, b);
  }
  return std::pair<Vec2, Vec2>(a.cast<double>(), b.cast<double>());
}

// The part of a polygon inside `box` (Sutherland-Hodgman, side by side). A
// polygon that is not convex may gain edges along the box's border: they
// lie outside the plot, so the fill inside it is the polygon's.
std::vector<Vec2> ClipPolygon(std::vector<WidePoint> polygon, const Rect& box) {
  for (const WidePoint& vertex : polygon) {
    if (!IsFinite(vertex)) return {};
  }
  for (const HalfPlane& side : Sides(box)) {
    std::vector<WidePoint> kept;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const WidePoint& from = polygon[i];
      const WidePoint& to = polygon[(i + 1) % polygon.size()];
      if (side.Contains(from)) kept.push_back(from);
      if (side.Contains(from) != side.Contains(to)) kept.push_back(side.Crossing(from, to));
    }
    polygon = std::move(kept);
  }
  std::vector<Vec2> clipped;
  for (const WidePoint& vertex : polygon) clipped.push_back(vertex.cast<double>());
  return clipped;
}

void PolygonPath(cairo_t* cr, const std::vector<Vec2>& polygon) {
  cairo_new_path(cr);
  for (const Vec2& vertex : polygon) cairo_line_to(cr, vertex.x(), vertex.y());
  cairo_close_path(cr);
}

// Past this radius in pixels a disc is not handed to cairo_arc, whose
// segments grow with the radius (10^300 pixels never ends).
constexpr double kMaxArcRadius = 1e5;

// A disc of `radius` pixels about `centre` as a path within `box`.
void DiscPath(cairo_t* cr, const WidePoint& centre, Wide radius, const Rect& box) {
  cairo_new_path(cr);
  if (!IsFinite(centre) || !std::isfinite(radius)) return;
  const WidePoint nearest =
      centre.cwiseMax(WidePoint(box.left, box.top)).cwiseMin(WidePoint(box.right(), box.bottom()));
  if ((nearest - centre).norm() > radius) return;  // misses the box
  if (radius <= kMaxArcRadius) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, static_cast<double>(centre.x()), static_cast<double>(centre.y()),
              static_cast<double>(radius), 0.0, kTwoPi);
    return;
  }
  const WidePoint middle(box.left + box.width / 2, box.top + box.height / 2);
  const Wide half_diagonal = std::hypot(box.width, box.height) / 2;
  const Wide distance = (middle - centre).norm();
  if (distance + half_diagonal <= radius) {  // covers the box
    PolygonPath(cr, {{box.left, box.top},
                     {box.right(), box.top},
                     {box.right(), box.bottom()},
                     {box.left, box.bottom()}});
    return;
  }
  // The box, seen from the centre (outside it: the radius exceeds the
  // box's diagonal), spans at most 2 asin(half diagonal / distance); 64
  // chords over that arc stray from it by far less than a pixel.
  const Wide towards = std::atan2(middle.y() - centre.y(), middle.x() - centre.x());
  const Wide half_angle = std::asin(std::min(Wide{1}, half_diagonal / distance));
  std::vector<WidePoint> pie = {centre};
  constexpr int kChords = 64;
  for (int k = 0; k <= kChords; ++k) {
    const Wide angle = towards - half_angle + 2 * half_angle * k / kChords;
    pie.push_back(centre + radius * WidePoint(std::cos(angle), std::sin(angle)));
  }
  PolygonPath(cr, ClipPolygon(std::move(pie), box));
}

// The box low..high (m) of a SceneView, centred and scaled into `plot`.
Frame FitFrame(const Vec2& low, const Vec2& high, const Rect& plot) {
  const Vec2 extent = high - low;
  const double scale = std::min(plot.width / extent.x(), plot.height / extent.y());
  const double width = scale * extent.x(), height = scale * extent.y();
  return {
      {plot.left + (plot.width - width) / 2, plot.top + (plot.height - height) / 2, width, height},
      low.x(),
      high.x(),
      low.y(),
      high.y()};
}

// A sensor whose field of view is drawn, and the colour it is drawn in.
struct Wedge {
  int sensor = 0;
  Rgb colour = kSensorColour;
};

// Each wedge lightly shaded and outlined; outlined only when `outline_only`
// (a window's tasked cameras, whose wedges overlap several times over).
void DrawFieldsOfView(Canvas& canvas, const Frame& frame, const Scene& scene,
                      const std::vector<Wedge>& wedges, bool outline_only) {
  cairo_t* cr = canvas.cr();
  const double scale = frame.pixels.width / (frame.x1 - frame.x0);
  // Reaches past every corner of the drawn area from any sensor inside it.
  const double far = std::hypot(frame.pixels.width, frame.pixels.height) * 2;
  const Rect guard = GuardBox(frame);
  cairo_set_line_width(cr, 0.8);
  for (const Wedge& wedge : wedges) {
    const Sensor& sensor = scene.sensors[wedge.sensor];
    const WidePoint pixel = ToPixel(frame, sensor.position);
    if (!Inside(guard, pixel)) continue;
    const double u = static_cast<double>(pixel.x()), v = static_cast<double>(pixel.y());
    const bool bounded = sensor.max_range * scale < far;
    const double radius = bounded ? sensor.max_range * scale : far;
    const bool omnidirectional = sensor.field_of_view >= kTwoPi;
    if (sensor.kind == SensorKind::kBearing && (bounded || !omnidirectional)) {
      // Page angles run clockwise: world angle a is page angle -a.
      const double half = std::min(sensor.field_of_view, kTwoPi) / 2;
      if (!omnidirectional) cairo_move_to(cr, u, v);
      cairo_arc(cr, u, v, radius, -sensor.heading - half, -sensor.heading + half);
      cairo_close_path(cr);
      if (!outline_only) {
        canvas.SetColour(wedge.colour, 0.05);
        cairo_fill_preserve(cr);
      }
    } else if (sensor.kind == SensorKind::kRange && bounded) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, u, v, radius, 0.0, kTwoPi);
    }
    canvas.SetColour(wedge.colour, outline_only ? 0.5 : 0.3);
    cairo_stroke(cr);  // the wedge's edge or the range circle; nothing otherwise
  }
}

void DrawOccluders(Canvas& canvas, const Frame& frame, const Scene& scene) {
  cairo_t* cr = canvas.cr();
  const double scale = frame.pixels.width / (frame.x1 - frame.x0);
  const Rect guard = GuardBox(frame);
  canvas.SetColour(kOccluderColour);
  for (const Occluder& occluder : scene.occluders) {
    std::visit(
        [&](const auto& shape) {
          using Shape = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<Shape, Segment>) {
            const auto wall =
                ClipSegment(ToPixel(frame, shape.from), ToPixel(frame, shape.to), guard);
            if (!wall) return;
            cairo_set_line_width(cr, 3.5);
            cairo_move_to(cr, wall->first.x(), wall->first.y());
            cairo_line_to(cr, wall->second.x(), wall->second.y());
            cairo_stroke(cr);
          } else if constexpr (std::is_same_v<Shape, Polygon>) {
            std::vector<WidePoint> pixels;
            for (const Vec2& vertex : shape.vertices) pixels.push_back(ToPixel(frame, vertex));
            PolygonPath(cr, ClipPolygon(std::move(pixels), guard));
            cairo_fill(cr);
          } else {
            DiscPath(cr, ToPixel(frame, shape.center), Wide{shape.radius} * scale, guard);
            cairo_fill(cr);
          }
        },
        occluder);
  }
}

void DrawTargets(Canvas& canvas, const Frame& frame, const SceneSnapshot& snapshot,
                 const std::vector<Vec2>& line_ends, const SceneView& view) {
  cairo_t* cr = canvas.cr();
  const Scene& scene = *snapshot.scene;
  const Rect guard = GuardBox(frame);
  cairo_set_line_width(cr, 2.0);
  for (int k : view.tracks) {
    const SnapshotTrack& track = snapshot.tracks[k];
    canvas.SetColour(PaletteColour(track.target));
    const WidePoint end = ToPixel(frame, line_ends[track.target]);
    for (int sensor : {track.sensor_a, track.sensor_b}) {
      const auto line = ClipSegment(ToPixel(frame, scene.sensors[sensor].position), end, guard);
      if (!line) continue;
      cairo_move_to(cr, line->first.x(), line->first.y());
      cairo_line_to(cr, line->second.x(), line->second.y());
    }
    cairo_stroke(cr);
  }
  const auto drawn = [&](const auto& per_target) {
    std::vector<int> targets;
    for (int target : view.targets) {
      if (target < static_cast<int>(per_target.size())) targets.push_back(target);
    }
    return targets;
  };
  for (int target : drawn(snapshot.beliefs)) {
    const Eigen::Matrix2Xd& particles = snapshot.beliefs[target].particles;
    const Eigen::Index stride = ParticleStride(particles.cols(), view.max_particles);
    for (Eigen::Index p = 0; p < particles.cols(); p += stride) {
      const WidePoint pixel = ToPixel(frame, particles.col(p));
      if (!Inside(guard, pixel)) continue;
      cairo_rectangle(cr, static_cast<double>(pixel.x()) - 0.9,
                      static_cast<double>(pixel.y()) - 0.9, 1.8, 1.8);
    }
    canvas.SetColour(PaletteColour(target), 0.6);
    cairo_fill(cr);
  }
  for (int target : drawn(snapshot.beliefs)) {
    const WidePoint mean = ToPixel(frame, snapshot.beliefs[target].mean);
    if (!Inside(guard, mean)) continue;
    DrawMarker(canvas, Marker::kCross, static_cast<double>(mean.x()), static_cast<double>(mean.y()),
               4.5, kInkColour);
  }
  for (int target : drawn(snapshot.true_positions)) {
    const WidePoint pixel = ToPixel(frame, snapshot.true_positions[target]);
    if (!Inside(guard, pixel)) continue;
    const double u = static_cast<double>(pixel.x()), v = static_cast<double>(pixel.y());
    DrawMarker(canvas, Marker::kDot, u, v, 4.5, kInkColour);
    DrawMarker(canvas, Marker::kDot, u, v, 3.3, PaletteColour(target));
  }
}

Marker SensorMarker(const Sensor& sensor) {
  if (sensor.kind == SensorKind::kRange) return Marker::kSquare;
  return sensor.field_of_view >= kTwoPi ? Marker::kDot : Marker::kTriangle;
}

void DrawSensors(Canvas& canvas, const Frame& frame, const Scene& scene,
                 const std::vector<int>& sensors) {
  const bool labelled = sensors.size() <= kMaxLabelledSensors;
  const Rect guard = GuardBox(frame);
  for (int i : sensors) {
    const Sensor& sensor = scene.sensors[i];
    const WidePoint pixel = ToPixel(frame, sensor.position);
    if (!Inside(guard, pixel)) continue;
    const double u = static_cast<double>(pixel.x()), v = static_cast<double>(pixel.y());
    const Marker marker = SensorMarker(sensor);
    DrawMarker(canvas, marker, u, v, marker == Marker::kTriangle ? 7.0 : 4.5, kSensorColour,
               sensor.heading);
    if (labelled) canvas.Text(std::to_string(i), u + 6, v - 8, kIndexFontSize);
  }
}

std::vector<LegendEntry> SnapshotLegend(const SceneSnapshot& snapshot) {
  const Scene& scene = *snapshot.scene;
  const auto has = [&](auto predicate) {
    return std::any_of(scene.sensors.begin(), scene.sensors.end(), predicate);
  };
  const Rgb first_target = PaletteColour(0);
  std::vector<LegendEntry> entries;
  const auto add = [&](bool present, LegendEntry entry) {
    if (present) entries.push_back(std::move(entry));
  };
  add(has([](const Sensor& s) { return s.kind == SensorKind::kBearing; }),
      {"camera", kSensorColour, Marker::kTriangle});
  add(has([](const Sensor& s) { return s.kind == SensorKind::kRange; }),
      {"range sensor", kSensorColour, Marker::kSquare});
  add(!scene.occluders.empty(), {"occluder", kOccluderColour, Marker::kPatch});
  add(!snapshot.true_positions.empty(), {"true position", first_target, Marker::kDot});
  add(!snapshot.beliefs.empty(), {"estimate", kInkColour, Marker::kCross});
  add(std::any_of(snapshot.beliefs.begin(), snapshot.beliefs.end(),
                  [](const TargetBelief& b) { return b.has_particles(); }),
      {"particles", first_target, Marker::kPatch});
  add(!snapshot.tracks.empty(), {"sensor pair", first_target, Marker::kLine});
  return entries;
}

// What a window adds to the legend: the tasked cameras' wedges, and what of
// the scene the window holds.
void AddWindowLegend(const SceneSnapshot& snapshot, const SceneView& view,
                     std::vector<LegendEntry>* entries) {
  if (!view.tracks.empty()) {
    entries->push_back({"tasked camera's view", PaletteColour(0), Marker::kLine});
  }
  const auto line = [&](std::string text) { entries->push_back({std::move(text)}); };
  line("window " + FormatMetres(view.high.x() - view.low.x()) + " square:");
  line(std::to_string(view.sensors.size()) + " of " +
       std::to_string(snapshot.scene->num_sensors()) + " sensors,");
  line(std::to_string(view.targets.size()) + " of " +
       std::to_string(std::max(snapshot.beliefs.size(), snapshot.true_positions.size())) +
       " targets,");
  line("<= " + std::to_string(view.max_particles) + " particles each");
}

// The whole scene in the legend column under the legend, from y down: the
// sensors per cell as a heat map (kOverviewCells along B's larger side,
// shade in proportion to the count, white for none) and the window as a
// rectangle, under a caption. Left out when the column is under 40 wide.
void DrawOverview(Canvas& canvas, const Rect& plot, const PictureSize& size, double y,
                  const Scene& scene, const SceneView& view) {
  const double left = LegendLeft(plot) + 4;
  const double width = std::min<double>(size.width - 8 - left, plot.bottom() - y - 30);
  if (width < 40) return;
  const Vec2 extent = view.scene_high - view.scene_low;
  const double cell = extent.maxCoeff() / kOverviewCells;
  const int columns = std::clamp(static_cast<int>(std::ceil(extent.x() / cell)), 1, kOverviewCells);
  const int rows = std::clamp(static_cast<int>(std::ceil(extent.y() / cell)), 1, kOverviewCells);
  std::vector<int> counts(static_cast<std::size_t>(columns) * rows, 0);
  for (const Sensor& sensor : scene.sensors) {
    if (!IsFinite(sensor.position) ||
        !((sensor.position.array() >= view.scene_low.array()).all() &&
          (sensor.position.array() <= view.scene_high.array()).all())) {
      continue;
    }
    const Vec2 offset = (sensor.position - view.scene_low) / cell;
    const int column = std::min(columns - 1, static_cast<int>(offset.x()));
    const int row = std::min(rows - 1, static_cast<int>(offset.y()));
    ++counts[static_cast<std::size_t>(rows - 1 - row) * columns + column];  // row 0 on top
  }
  const int most = *std::max_element(counts.begin(), counts.end());

  canvas.Text("whole scene: sensors", left, y + 6, kCaptionFontSize);
  canvas.Text("per " + FormatMetres(cell) + " cell, 0 to " + std::to_string(most), left, y + 19,
              kCaptionFontSize);
  const Frame frame = FitFrame(view.scene_low, view.scene_high, {left, y + 30, width, width});
  cairo_t* cr = canvas.cr();
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> heat(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, columns, rows), cairo_surface_destroy);
  if (const cairo_status_t status = cairo_surface_status(heat.get());
      status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("scene overview: ") + cairo_status_to_string(status));
  }
  unsigned char* pixels = cairo_image_surface_get_data(heat.get());
  const int stride = cairo_image_surface_get_stride(heat.get());
  for (int row = 0; row < rows; ++row) {
    auto* line =
        reinterpret_cast<std::uint32_t*>(pixels + static_cast<std::ptrdiff_t>(row) * stride);
    for (int column = 0; column < columns; ++column) {
      // Premultiplied ARGB: the sensor colour at opacity count / most.
      const double alpha = most > 0 ? counts[static_cast<std::size_t>(row) * columns + column] /
                                          static_cast<double>(most)
                                    : 0.0;
      const auto channel = [&](double value) {
        return static_cast<std::uint32_t>(std::lround(255 * value * alpha));
      };
      line[column] = channel(1.0) << 24 | channel(kSensorColour.r) << 16 |
                     channel(kSensorColour.g) << 8 | channel(kSensorColour.b);
    }
  }
  cairo_surface_mark_dirty(heat.get());
  cairo_save(cr);
  cairo_rectangle(cr, frame.pixels.left, frame.pixels.top, frame.pixels.width, frame.pixels.height);
  cairo_clip(cr);
  const double scale = frame.pixels.width / extent.x();  // pixels per metre
  cairo_translate(cr, frame.pixels.left, frame.pixels.top);
  cairo_scale(cr, cell * scale, cell * scale);
  cairo_set_source_surface(cr, heat.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_set_line_width(cr, 1.0);
  canvas.SetColour(kAxisColour);
  cairo_rectangle(cr, frame.pixels.left, frame.pixels.top, frame.pixels.width, frame.pixels.height);
  cairo_stroke(cr);
  cairo_set_line_width(cr, 1.5);
  canvas.SetColour(kWindowColour);
  const double u0 = std::clamp(frame.X(view.low.x()), frame.pixels.left, frame.pixels.right());
  const double u1 = std::clamp(frame.X(view.high.x()), frame.pixels.left, frame.pixels.right());
  const double v0 = std::clamp(frame.Y(view.high.y()), frame.pixels.top, frame.pixels.bottom());
  const double v1 = std::clamp(frame.Y(view.low.y()), frame.pixels.top, frame.pixels.bottom());
  cairo_rectangle(cr, u0, v0, u1 - u0, v1 - v0);
  cairo_stroke(cr);
}

}  // namespace

std::string RenderSceneSnapshot(const SceneSnapshot& snapshot, ImageFormat format,
                                PictureSize size) {
  FOA_CHECK(snapshot.scene != nullptr) << "a scene snapshot needs its scene";
  const Scene& scene = *snapshot.scene;
  const std::vector<Vec2> line_ends = [&] {
    if (!snapshot.true_positions.empty()) return snapshot.true_positions;
    std::vector<Vec2> means;
    for (const TargetBelief& belief : snapshot.beliefs) means.push_back(belief.mean);
    return means;
  }();
  for (const SnapshotTrack& track : snapshot.tracks) {
    FOA_CHECK(track.sensor_a >= 0 && track.sensor_a < scene.num_sensors() && track.sensor_b >= 0 &&
              track.sensor_b < scene.num_sensors() && track.target >= 0 &&
              track.target < static_cast<int>(line_ends.size()))
        << "track (" << track.sensor_a << ", " << track.sensor_b << ", " << track.target
        << ") outside " << scene.num_sensors() << " sensors and " << line_ends.size() << " targets";
  }

  Canvas canvas(format, size);
  const Rect plot = canvas.PlotRect();
  const SceneView view =
      ChooseSceneView(scene, snapshot.region, line_ends, snapshot.tracks, snapshot.view);
  const Frame frame = FitFrame(view.low, view.high, plot);
  DrawAxes(canvas, frame, NiceTicks(frame.x0, frame.x1, MaxIntervals(frame.pixels.width)),
           NiceTicks(frame.y0, frame.y1, MaxIntervals(frame.pixels.height)));
  DrawAxisLabels(canvas, frame.pixels, "x (m)", "y (m)");
  cairo_t* cr = canvas.cr();
  cairo_save(cr);
  cairo_rectangle(cr, frame.pixels.left, frame.pixels.top, frame.pixels.width, frame.pixels.height);
  cairo_clip(cr);
  std::vector<Wedge> wedges;
  if (view.windowed) {
    for (int k : view.tracks) {  // a tasked camera in its target's colour
      const SnapshotTrack& track = snapshot.tracks[k];
      for (int sensor : {track.sensor_a, track.sensor_b}) {
        wedges.push_back({sensor, PaletteColour(track.target)});
      }
    }
  } else {
    for (int sensor : view.wedge_sensors) wedges.push_back({sensor, kSensorColour});
  }
  DrawFieldsOfView(canvas, frame, scene, wedges, view.windowed);
  DrawOccluders(canvas, frame, scene);
  DrawTargets(canvas, frame, snapshot, line_ends, view);
  DrawSensors(canvas, frame, scene, view.sensors);
  cairo_restore(cr);
  canvas.Title(snapshot.title);
  std::vector<LegendEntry> legend = SnapshotLegend(snapshot);
  if (view.windowed) AddWindowLegend(snapshot, view, &legend);
  const double below = DrawLegend(canvas, LegendLeft(plot), plot.top + 8, legend);
  if (view.windowed) DrawOverview(canvas, plot, size, below, scene, view);
  return canvas.Finish();
}

}  // namespace foa::simulation
