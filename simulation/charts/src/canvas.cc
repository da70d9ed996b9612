#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "foa/check.h"
#include "foa/simulation/chart_style.h"
#include "foa/simulation/charts.h"

namespace foa::simulation {

namespace internal {

Rgb PaletteColour(int index) {
  static constexpr Rgb kPalette[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                                     {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                                     {0.89, 0.47, 0.76}, {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81},
                                     {0.40, 0.40, 0.95}};
  constexpr int kCount = static_cast<int>(std::size(kPalette));
  return kPalette[((index % kCount) + kCount) % kCount];
}

namespace {

// Ticks at step * (first + k), k = 0, 1, ...: whole multiples, so no drift.
// The cap only matters where doubles run out of digits (first ~ 1e16).
Ticks MakeTicks(double step, double first, double last) {
  Ticks ticks{step, {}};
  const int count = static_cast<int>(std::clamp(last - first, 0.0, 1000.0));
  for (int k = 0; k <= count; ++k) {
    const double multiple = first + k;
    ticks.values.push_back(multiple == 0.0 ? 0.0 : multiple * step);  // never -0
  }
  return ticks;
}

// The 1-2-5 step of NiceTicks, with its (sanitised) span.
double NiceStep(double& low, double& high, int max_intervals) {
  if (!std::isfinite(low)) low = 0.0;
  if (!std::isfinite(high - low) || !(high > low)) high = low + 1.0;
  const double span = high - low;
  const double intervals = std::max(1, max_intervals);
  const double magnitude = std::pow(10.0, std::floor(std::log10(span / intervals)));
  for (double multiple : {1.0, 2.0, 5.0}) {
    // The 1e-9 keeps a span of exactly k steps (0 to 10 in steps of 2) at k.
    if (span / (multiple * magnitude) <= intervals * (1.0 + 1e-9)) return multiple * magnitude;
  }
  return 10.0 * magnitude;
}

}  // namespace

Ticks NiceTicks(double low, double high, int max_intervals) {
  const double step = NiceStep(low, high, max_intervals);
  return MakeTicks(step, std::ceil(low / step - 1e-9), std::floor(high / step + 1e-9));
}

Ticks NiceAxis(double low, double high, int max_intervals) {
  const double step = NiceStep(low, high, max_intervals);
  return MakeTicks(step, std::floor(low / step + 1e-9), std::ceil(high / step - 1e-9));
}

}  // namespace internal

namespace {

using internal::Rgb;
using internal::Ticks;

constexpr char kFontFamily[] = "sans-serif";
constexpr double kTitleFontSize = 15.0;
constexpr double kLabelFontSize = 12.0;
constexpr double kTickFontSize = 10.0;
constexpr double kLegendFontSize = 11.0;
constexpr double kIndexFontSize = 8.0;
constexpr double kLegendRowHeight = 18.0;
constexpr int kMaxDrawnParticles = 500;  // per target
constexpr int kMaxLabelledSensors = 200;

[[noreturn]] void ThrowCairoError(cairo_status_t status) {
  throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(status));
}

// cairo's write callback: appends to the std::string behind `closure`.
cairo_status_t AppendBytes(void* closure, const unsigned char* data, unsigned int length) {
  try {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  } catch (...) {  // no exception may cross cairo's C frames
    return CAIRO_STATUS_WRITE_ERROR;
  }
}

std::string EscapeXml(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

// A pixel rectangle.
struct Rect {
  double left = 0.0;
  double top = 0.0;
  double width = 1.0;
  double height = 1.0;
  double right() const { return left + width; }
  double bottom() const { return top + height; }
};

// A linear map from the data box [x0, x1] x [y0, y1] onto a pixel
// rectangle, y up.
struct Frame {
  Rect pixels;
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  double X(double x) const { return pixels.left + (x - x0) * (pixels.width / (x1 - x0)); }
  double Y(double y) const { return pixels.top + (y1 - y) * (pixels.height / (y1 - y0)); }
};

// How many tick intervals fit along `pixels`: one per ~80 pixels, at least 2.
int MaxIntervals(double pixels, double pixels_per_interval = 80.0) {
  return std::max(2, static_cast<int>(pixels / pixels_per_interval));
}

// A cairo surface and context for one picture; Finish() returns its bytes.
class Canvas {
 public:
  Canvas(ImageFormat format, PictureSize size) : format_(format), size_(size) {
    FOA_CHECK(size.width >= 100 && size.height >= 100)
        << "picture size " << size.width << "x" << size.height << " is below 100";
    surface_.reset(
        format == ImageFormat::kPng
            ? cairo_image_surface_create(CAIRO_FORMAT_RGB24, size.width, size.height)
            : cairo_svg_surface_create_for_stream(AppendBytes, &bytes_, size.width, size.height));
    if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
      ThrowCairoError(cairo_surface_status(surface_.get()));
    }
    cr_.reset(cairo_create(surface_.get()));
    SetColour(internal::kBackgroundColour);
    cairo_paint(cr_.get());
    cairo_set_line_join(cr_.get(), CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr_.get(), CAIRO_LINE_CAP_ROUND);
  }
  Canvas(const Canvas&) = delete;  // cairo holds &bytes_
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_.get(); }

  // The plot rectangle of picture_style.h.
  Rect PlotRect() const {
    const double f = std::min({1.0, size_.width / internal::kFullLayoutWidth,
                               size_.height / internal::kFullLayoutHeight});
    return {f * internal::kPlotLeft, f * internal::kPlotTop,
            std::max(1.0, size_.width - f * (internal::kPlotLeft + internal::kPlotRight)),
            std::max(1.0, size_.height - f * (internal::kPlotTop + internal::kPlotBottom))};
  }

  void SetColour(const Rgb& colour, double alpha = 1.0) {
    cairo_set_source_rgba(cr_.get(), colour.r, colour.g, colour.b, alpha);
  }

  // Text whose baseline is about 0.36 size below y (so it is centred on y),
  // starting `align` (0 left, 0.5 centre, 1 right) of its width left of x,
  // turned by `angle` (rad, clockwise on the page) about (x, y).
  void Text(const std::string& text, double x, double y, double size, double align = 0.0,
            const Rgb& colour = internal::kInkColour, bool bold = false, double angle = 0.0) {
    if (text.empty()) return;
    cairo_t* cr = cr_.get();
    cairo_save(cr);
    cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t extents;
    cairo_text_extents(cr, text.c_str(), &extents);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, angle);
    cairo_move_to(cr, -align * extents.x_advance, 0.36 * size);
    SetColour(colour);
    cairo_show_text(cr, text.c_str());
    cairo_new_path(cr);  // the move_to above is not part of the saved state
    cairo_restore(cr);
  }

  // The title, centred over the plot; an SVG also gets it as <title>.
  void Title(const std::string& title) {
    const Rect plot = PlotRect();
    Text(title, plot.left + plot.width / 2, plot.top / 2, kTitleFontSize, 0.5, internal::kInkColour,
         /*bold=*/true);
    title_ = title;
  }

  std::string Finish() {
    if (cairo_status(cr_.get()) != CAIRO_STATUS_SUCCESS) ThrowCairoError(cairo_status(cr_.get()));
    cr_.reset();
    if (format_ == ImageFormat::kPng) {
      const cairo_status_t status =
          cairo_surface_write_to_png_stream(surface_.get(), AppendBytes, &bytes_);
      if (status != CAIRO_STATUS_SUCCESS) ThrowCairoError(status);
      return std::move(bytes_);
    }
    cairo_surface_finish(surface_.get());
    if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
      ThrowCairoError(cairo_surface_status(surface_.get()));
    }
    const size_t svg_open = bytes_.find("<svg");
    const size_t svg_end = svg_open == std::string::npos ? svg_open : bytes_.find('>', svg_open);
    if (!title_.empty() && svg_end != std::string::npos) {
      bytes_.insert(svg_end + 1, "\n<title>" + EscapeXml(title_) + "</title>");
    }
    return std::move(bytes_);
  }

 private:
  struct SurfaceDeleter {
    void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
  };
  struct ContextDeleter {
    void operator()(cairo_t* cr) const { cairo_destroy(cr); }
  };

  ImageFormat format_;
  PictureSize size_;
  std::string bytes_;
  std::string title_;
  // Declared after bytes_: the SVG surface writes into bytes_ when destroyed.
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface_;
  std::unique_ptr<cairo_t, ContextDeleter> cr_;
};

// A tick value with as many decimals as its step needs (step 0.05: two).
std::string FormatTick(double value, double step) {
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 9);
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string FormatNumber(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// Grid lines at the ticks, the frame, and the tick labels (x labels below
// only when label_x).
void DrawAxes(Canvas& canvas, const Frame& frame, const Ticks& x_ticks, const Ticks& y_ticks,
              bool label_x = true) {
  cairo_t* cr = canvas.cr();
  const Rect& r = frame.pixels;
  // Lines on pixel centres stay one pixel wide and crisp.
  const auto crisp = [](double pixel) { return std::floor(pixel) + 0.5; };
  cairo_set_line_width(cr, 1.0);
  for (double x : x_ticks.values) {
    cairo_move_to(cr, crisp(frame.X(x)), r.top);
    cairo_line_to(cr, crisp(frame.X(x)), r.bottom());
  }
  for (double y : y_ticks.values) {
    cairo_move_to(cr, r.left, crisp(frame.Y(y)));
    cairo_line_to(cr, r.right(), crisp(frame.Y(y)));
  }
  canvas.SetColour(internal::kGridColour);
  cairo_stroke(cr);
  cairo_rectangle(cr, crisp(r.left), crisp(r.top), std::round(r.width), std::round(r.height));
  canvas.SetColour(internal::kAxisColour);
  cairo_stroke(cr);
  if (label_x) {
    for (double x : x_ticks.values) {
      canvas.Text(FormatTick(x, x_ticks.step), frame.X(x), r.bottom() + 11, kTickFontSize, 0.5);
    }
  }
  for (double y : y_ticks.values) {
    canvas.Text(FormatTick(y, y_ticks.step), r.left - 5, frame.Y(y), kTickFontSize, 1.0);
  }
}

// The x label under `plot`, the y label turned up along its left side.
void DrawAxisLabels(Canvas& canvas, const Rect& plot, const std::string& x_label,
                    const std::string& y_label) {
  canvas.Text(x_label, plot.left + plot.width / 2, plot.bottom() + 30, kLabelFontSize, 0.5);
  canvas.Text(y_label, plot.left - 44, plot.top + plot.height / 2, kLabelFontSize, 0.5,
              internal::kInkColour, false, -kPi / 2);
}

enum class Marker { kNone, kLine, kDot, kSquare, kTriangle, kCross, kPatch };

// A marker of radius r centred on (x, y); a triangle points along `angle`
// (rad, counter-clockwise on the page).
void DrawMarker(Canvas& canvas, Marker marker, double x, double y, double r, const Rgb& colour,
                double angle = 0.0) {
  cairo_t* cr = canvas.cr();
  cairo_new_path(cr);
  canvas.SetColour(colour);
  switch (marker) {
    case Marker::kNone:
      return;
    case Marker::kLine:
      cairo_set_line_width(cr, 2.0);
      cairo_move_to(cr, x - 1.5 * r, y);
      cairo_line_to(cr, x + 1.5 * r, y);
      cairo_stroke(cr);
      return;
    case Marker::kDot:
      cairo_new_sub_path(cr);
      cairo_arc(cr, x, y, r, 0.0, kTwoPi);
      break;
    case Marker::kSquare:
      cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
      break;
    case Marker::kPatch:
      cairo_rectangle(cr, x - 1.2 * r, y - 0.8 * r, 2.4 * r, 1.6 * r);
      break;
    case Marker::kTriangle:
      // The tip at angle, the base corners 140 degrees either side: the
      // centre lies well inside.
      for (double corner : {0.0, 2.443, -2.443}) {
        cairo_line_to(cr, x + r * std::cos(angle + corner), y - r * std::sin(angle + corner));
      }
      cairo_close_path(cr);
      break;
    case Marker::kCross:
      cairo_set_line_width(cr, 1.6);
      cairo_move_to(cr, x - r, y - r);
      cairo_line_to(cr, x + r, y + r);
      cairo_move_to(cr, x - r, y + r);
      cairo_line_to(cr, x + r, y - r);
      cairo_stroke(cr);
      return;
  }
  cairo_fill(cr);
}

struct LegendEntry {
  std::string label;
  Rgb colour = internal::kInkColour;
  Marker marker = Marker::kNone;  // kNone: a plain line of text
};

// Entries one per row from (x, y) down, in the legend column; returns the y
// below the last.
double DrawLegend(Canvas& canvas, double x, double y, const std::vector<LegendEntry>& entries) {
  for (const LegendEntry& entry : entries) {
    DrawMarker(canvas, entry.marker, x + 8, y, 4.0, entry.colour);
    canvas.Text(entry.label, x + 20, y, kLegendFontSize);
    y += kLegendRowHeight;
  }
  return y;
}

double LegendLeft(const Rect& plot) { return plot.right() + 14; }

// ---- Scene snapshot ----
//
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

// The drawn area B of pictures.h, centred and scaled into the plot.
Frame SnapshotFrame(const SceneSnapshot& snapshot, const Rect& plot) {
  const Region& region = snapshot.region;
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
  for (const Sensor& sensor : snapshot.scene->sensors) {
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

void DrawFieldsOfView(Canvas& canvas, const Frame& frame, const Scene& scene) {
  cairo_t* cr = canvas.cr();
  const double scale = frame.pixels.width / (frame.x1 - frame.x0);
  // Reaches past every corner of the drawn area from any sensor inside it.
  const double far = std::hypot(frame.pixels.width, frame.pixels.height) * 2;
  const Rect guard = GuardBox(frame);
  cairo_set_line_width(cr, 0.8);
  for (const Sensor& sensor : scene.sensors) {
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
      canvas.SetColour(internal::kSensorColour, 0.05);
      cairo_fill_preserve(cr);
    } else if (sensor.kind == SensorKind::kRange && bounded) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, u, v, radius, 0.0, kTwoPi);
    }
    canvas.SetColour(internal::kSensorColour, 0.3);
    cairo_stroke(cr);  // the wedge's edge or the range circle; nothing otherwise
  }
}

void DrawOccluders(Canvas& canvas, const Frame& frame, const Scene& scene) {
  cairo_t* cr = canvas.cr();
  const double scale = frame.pixels.width / (frame.x1 - frame.x0);
  const Rect guard = GuardBox(frame);
  canvas.SetColour(internal::kOccluderColour);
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
                 const std::vector<Vec2>& line_ends) {
  cairo_t* cr = canvas.cr();
  const Scene& scene = *snapshot.scene;
  const Rect guard = GuardBox(frame);
  cairo_set_line_width(cr, 2.0);
  for (const SnapshotTrack& track : snapshot.tracks) {
    canvas.SetColour(internal::PaletteColour(track.target));
    const WidePoint end = ToPixel(frame, line_ends[track.target]);
    for (int sensor : {track.sensor_a, track.sensor_b}) {
      const auto line = ClipSegment(ToPixel(frame, scene.sensors[sensor].position), end, guard);
      if (!line) continue;
      cairo_move_to(cr, line->first.x(), line->first.y());
      cairo_line_to(cr, line->second.x(), line->second.y());
    }
    cairo_stroke(cr);
  }
  for (size_t target = 0; target < snapshot.beliefs.size(); ++target) {
    const Eigen::Matrix2Xd& particles = snapshot.beliefs[target].particles;
    // Every stride-th particle: at most kMaxDrawnParticles, the same ones
    // every time.
    const Eigen::Index stride = (particles.cols() + kMaxDrawnParticles - 1) / kMaxDrawnParticles;
    for (Eigen::Index p = 0; p < particles.cols(); p += stride) {
      const WidePoint pixel = ToPixel(frame, particles.col(p));
      if (!Inside(guard, pixel)) continue;
      cairo_rectangle(cr, static_cast<double>(pixel.x()) - 0.9,
                      static_cast<double>(pixel.y()) - 0.9, 1.8, 1.8);
    }
    canvas.SetColour(internal::PaletteColour(static_cast<int>(target)), 0.6);
    cairo_fill(cr);
  }
  for (const TargetBelief& belief : snapshot.beliefs) {
    const WidePoint mean = ToPixel(frame, belief.mean);
    if (!Inside(guard, mean)) continue;
    DrawMarker(canvas, Marker::kCross, static_cast<double>(mean.x()), static_cast<double>(mean.y()),
               4.5, internal::kInkColour);
  }
  for (size_t target = 0; target < snapshot.true_positions.size(); ++target) {
    const WidePoint pixel = ToPixel(frame, snapshot.true_positions[target]);
    if (!Inside(guard, pixel)) continue;
    const double u = static_cast<double>(pixel.x()), v = static_cast<double>(pixel.y());
    DrawMarker(canvas, Marker::kDot, u, v, 4.5, internal::kInkColour);
    DrawMarker(canvas, Marker::kDot, u, v, 3.3, internal::PaletteColour(static_cast<int>(target)));
  }
}

Marker SensorMarker(const Sensor& sensor) {
  if (sensor.kind == SensorKind::kRange) return Marker::kSquare;
  return sensor.field_of_view >= kTwoPi ? Marker::kDot : Marker::kTriangle;
}

void DrawSensors(Canvas& canvas, const Frame& frame, const Scene& scene) {
  const bool labelled = scene.num_sensors() <= kMaxLabelledSensors;
  const Rect guard = GuardBox(frame);
  for (int i = 0; i < scene.num_sensors(); ++i) {
    const Sensor& sensor = scene.sensors[i];
    const WidePoint pixel = ToPixel(frame, sensor.position);
    if (!Inside(guard, pixel)) continue;
    const double u = static_cast<double>(pixel.x()), v = static_cast<double>(pixel.y());
    const Marker marker = SensorMarker(sensor);
    DrawMarker(canvas, marker, u, v, marker == Marker::kTriangle ? 7.0 : 4.5,
               internal::kSensorColour, sensor.heading);
    if (labelled) canvas.Text(std::to_string(i), u + 6, v - 8, kIndexFontSize);
  }
}

std::vector<LegendEntry> SnapshotLegend(const SceneSnapshot& snapshot) {
  const Scene& scene = *snapshot.scene;
  const auto has = [&](auto predicate) {
    return std::any_of(scene.sensors.begin(), scene.sensors.end(), predicate);
  };
  const Rgb first_target = internal::PaletteColour(0);
  std::vector<LegendEntry> entries;
  const auto add = [&](bool present, LegendEntry entry) {
    if (present) entries.push_back(std::move(entry));
  };
  add(has([](const Sensor& s) { return s.kind == SensorKind::kBearing; }),
      {"camera", internal::kSensorColour, Marker::kTriangle});
  add(has([](const Sensor& s) { return s.kind == SensorKind::kRange; }),
      {"range sensor", internal::kSensorColour, Marker::kSquare});
  add(!scene.occluders.empty(), {"occluder", internal::kOccluderColour, Marker::kPatch});
  add(!snapshot.true_positions.empty(), {"true position", first_target, Marker::kDot});
  add(!snapshot.beliefs.empty(), {"estimate", internal::kInkColour, Marker::kCross});
  add(std::any_of(snapshot.beliefs.begin(), snapshot.beliefs.end(),
                  [](const TargetBelief& b) { return b.has_particles(); }),
      {"particles", first_target, Marker::kPatch});
  add(!snapshot.tracks.empty(), {"sensor pair", first_target, Marker::kLine});
  return entries;
}

// ---- Line chart and histograms ----

// The smallest and largest finite values of all series, with 0.
std::pair<double, double> FiniteRangeWithZero(const std::vector<ChartSeries>& series) {
  double low = 0.0, high = 0.0;
  for (const ChartSeries& s : series) {
    for (double value : s.values) {
      if (!std::isfinite(value)) continue;
      low = std::min(low, value);
      high = std::max(high, value);
    }
  }
  return {low, high};
}

// Counts of one histogram panel.
struct PanelCounts {
  std::vector<int> bins;
  int above = 0, below = 0, not_finite = 0, finite = 0;
  double sum = 0.0;
};

PanelCounts CountPanel(const ChartSeries& panel, int bins, double x_max) {
  PanelCounts counts;
  counts.bins.assign(bins, 0);
  for (double value : panel.values) {
    if (!std::isfinite(value)) {
      ++counts.not_finite;
      continue;
    }
    ++counts.finite;
    counts.sum += value;
    counts.above += value > x_max;
    counts.below += value < 0.0;
    // Clamped in double first: value / x_max may be huge.
    const double bin = std::clamp(std::floor(value / x_max * bins), 0.0, bins - 1.0);
    ++counts.bins[static_cast<int>(bin)];
  }
  return counts;
}

std::vector<LegendEntry> PanelLegend(const ChartSeries& panel, const PanelCounts& counts,
                                     double x_max, const Rgb& colour) {
  std::vector<LegendEntry> entries = {{panel.label, colour, Marker::kPatch}};
  if (counts.finite > 0) entries.push_back({"mean " + FormatNumber(counts.sum / counts.finite)});
  const auto add_count = [&](int count, const std::string& what) {
    if (count > 0) entries.push_back({std::to_string(count) + " " + what});
  };
  add_count(counts.above, "above " + FormatNumber(x_max));
  add_count(counts.below, "below 0");
  add_count(counts.not_finite, "not finite");
  return entries;
}

}  // namespace

const char* ImageFormatExtension(ImageFormat format) {
  return format == ImageFormat::kPng ? "png" : "svg";
}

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
  const Frame frame = SnapshotFrame(snapshot, plot);
  DrawAxes(canvas, frame, internal::NiceTicks(frame.x0, frame.x1, MaxIntervals(frame.pixels.width)),
           internal::NiceTicks(frame.y0, frame.y1, MaxIntervals(frame.pixels.height)));
  DrawAxisLabels(canvas, frame.pixels, "x (m)", "y (m)");
  cairo_t* cr = canvas.cr();
  cairo_save(cr);
  cairo_rectangle(cr, frame.pixels.left, frame.pixels.top, frame.pixels.width, frame.pixels.height);
  cairo_clip(cr);
  DrawFieldsOfView(canvas, frame, scene);
  DrawOccluders(canvas, frame, scene);
  DrawTargets(canvas, frame, snapshot, line_ends);
  DrawSensors(canvas, frame, scene);
  cairo_restore(cr);
  canvas.Title(snapshot.title);
  DrawLegend(canvas, LegendLeft(plot), plot.top + 8, SnapshotLegend(snapshot));
  return canvas.Finish();
}

std::string RenderLineChart(const LineChart& chart, ImageFormat format, PictureSize size) {
  Canvas canvas(format, size);
  const Rect plot = canvas.PlotRect();
  size_t steps = 0;
  for (const ChartSeries& series : chart.series) steps = std::max(steps, series.values.size());
  const double x_max = steps <= 1 ? 1.0 : static_cast<double>(steps - 1);
  const auto [y_low, y_high] = FiniteRangeWithZero(chart.series);
  const Ticks y_ticks = internal::NiceAxis(y_low, y_high, MaxIntervals(plot.height, 60.0));
  const Frame frame{plot, 0.0, x_max, y_ticks.values.front(), y_ticks.values.back()};
  DrawAxes(canvas, frame, internal::NiceTicks(0.0, x_max, MaxIntervals(plot.width)), y_ticks);
  DrawAxisLabels(canvas, plot, chart.x_label, chart.y_label);

  cairo_t* cr = canvas.cr();
  std::vector<LegendEntry> legend;
  for (size_t i = 0; i < chart.series.size(); ++i) {
    const std::vector<double>& values = chart.series[i].values;
    const auto finite = [&](size_t j) { return j < values.size() && std::isfinite(values[j]); };
    for (size_t j = 0; j < values.size(); ++j) {
      if (!finite(j)) continue;
      const double u = frame.X(static_cast<double>(j)), v = frame.Y(values[j]);
      if (j > 0 && finite(j - 1)) {
        cairo_line_to(cr, u, v);
      } else if (finite(j + 1)) {
        cairo_move_to(cr, u, v);
      } else {  // alone between gaps: a dot, stroked with the line below
        cairo_new_sub_path(cr);
        cairo_arc(cr, u, v, 1.0, 0.0, kTwoPi);
      }
    }
    const Rgb colour = internal::PaletteColour(static_cast<int>(i));
    canvas.SetColour(colour);
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
    legend.push_back({chart.series[i].label, colour, Marker::kLine});
  }
  canvas.Title(chart.title);
  DrawLegend(canvas, LegendLeft(plot), plot.top + 8, legend);
  return canvas.Finish();
}

std::string RenderHistograms(const Histograms& histograms, ImageFormat format, PictureSize size) {
  FOA_CHECK(histograms.bins >= 1) << "histograms need at least one bin, not " << histograms.bins;
  FOA_CHECK(!histograms.x_max || (std::isfinite(*histograms.x_max) && *histograms.x_max > 0.0))
      << "histogram x_max " << *histograms.x_max << " is not finite and > 0";
  double x_max = histograms.x_max.value_or(FiniteRangeWithZero(histograms.panels).second);
  if (x_max <= 0.0) x_max = 1.0;

  Canvas canvas(format, size);
  const Rect plot = canvas.PlotRect();
  const int num_panels = static_cast<int>(histograms.panels.size());
  constexpr double kGap = 14.0;  // between panels
  const double panel_height =
      std::max(1.0, (plot.height - kGap * (num_panels - 1)) / std::max(1, num_panels));
  const Ticks x_ticks = internal::NiceTicks(0.0, x_max, MaxIntervals(plot.width));
  const double bin_width = x_max / histograms.bins;
  cairo_t* cr = canvas.cr();
  for (int i = 0; i < num_panels; ++i) {
    const ChartSeries& panel = histograms.panels[i];
    const PanelCounts counts = CountPanel(panel, histograms.bins, x_max);
    const int most = *std::max_element(counts.bins.begin(), counts.bins.end());
    const Rect pixels{plot.left, plot.top + i * (panel_height + kGap), plot.width, panel_height};
    const Ticks y_ticks = internal::NiceAxis(0.0, most, MaxIntervals(panel_height, 40.0));
    const Frame frame{pixels, 0.0, x_max, 0.0, y_ticks.values.back()};
    DrawAxes(canvas, frame, x_ticks, y_ticks, /*label_x=*/i == num_panels - 1);

    // Bars a little apart, so neighbours stay distinguishable.
    const double inset = std::min(0.5, 0.15 * (frame.X(bin_width) - frame.X(0.0)));
    for (int bin = 0; bin < histograms.bins; ++bin) {
      if (counts.bins[bin] == 0) continue;
      const double u0 = frame.X(bin * bin_width) + inset;
      const double u1 = frame.X((bin + 1) * bin_width) - inset;
      cairo_rectangle(cr, u0, frame.Y(counts.bins[bin]), u1 - u0,
                      frame.Y(0.0) - frame.Y(counts.bins[bin]));
    }
    const Rgb colour = internal::PaletteColour(i);
    canvas.SetColour(colour);
    cairo_fill(cr);
    const double mean = counts.sum / counts.finite;  // NaN without samples: not drawn
    if (mean >= 0.0 && mean <= x_max) {
      const double dashes[] = {4.0, 3.0};
      cairo_set_dash(cr, dashes, 2, 0.0);
      cairo_set_line_width(cr, 1.5);
      cairo_move_to(cr, frame.X(mean), pixels.top);
      cairo_line_to(cr, frame.X(mean), pixels.bottom());
      canvas.SetColour(internal::kInkColour);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
    DrawLegend(canvas, LegendLeft(plot), pixels.top + 8, PanelLegend(panel, counts, x_max, colour));
  }
  DrawAxisLabels(canvas, plot, histograms.x_label, "count");
  canvas.Title(histograms.title);
  return canvas.Finish();
}

}  // namespace foa::simulation
