// The chart kit's canvas (canvas.h): the cairo surface, the axes, the
// markers and the legend, with the palette and the ticks of chart_style.h.
#include "foa/simulation/canvas.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "foa/check.h"
#include "foa/geometry.h"
#include "foa/simulation/chart_style.h"
#include "internal/png_encoder.h"

namespace foa::simulation {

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

namespace {

constexpr char kFontFamily[] = "sans-serif";
constexpr double kTitleFontSize = 15.0;
constexpr double kLabelFontSize = 12.0;
constexpr double kLegendFontSize = 11.0;
constexpr double kLegendRowHeight = 18.0;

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

// A tick value with as many decimals as its step needs (step 0.05: two).
std::string FormatTick(double value, double step) {
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 9);
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace

int MaxIntervals(double pixels, double pixels_per_interval) {
  return std::max(2, static_cast<int>(pixels / pixels_per_interval));
}

Canvas::Canvas(ImageFormat format, PictureSize size) : format_(format), size_(size) {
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
  SetColour(kBackgroundColour);
  cairo_paint(cr_.get());
  cairo_set_line_join(cr_.get(), CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_.get(), CAIRO_LINE_CAP_ROUND);
}

Rect Canvas::PlotRect() const {
  const double f =
      std::min({1.0, size_.width / kFullLayoutWidth, size_.height / kFullLayoutHeight});
  return {f * kPlotLeft, f * kPlotTop, std::max(1.0, size_.width - f * (kPlotLeft + kPlotRight)),
          std::max(1.0, size_.height - f * (kPlotTop + kPlotBottom))};
}

void Canvas::SetColour(const Rgb& colour, double alpha) {
  cairo_set_source_rgba(cr_.get(), colour.r, colour.g, colour.b, alpha);
}

void Canvas::Text(const std::string& text, double x, double y, double size, double align,
                  const Rgb& colour, bool bold, double angle) {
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

void Canvas::Title(const std::string& title) {
  const Rect plot = PlotRect();
  Text(title, plot.left + plot.width / 2, plot.top / 2, kTitleFontSize, 0.5, kInkColour,
       /*bold=*/true);
  title_ = title;
}

std::string Canvas::Finish() {
  if (cairo_status(cr_.get()) != CAIRO_STATUS_SUCCESS) ThrowCairoError(cairo_status(cr_.get()));
  cr_.reset();
  if (format_ == ImageFormat::kPng) {
    return internal::EncodeRgb24Png(surface_.get());
  }
  cairo_surface_finish(surface_.get());
  if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
    ThrowCairoError(cairo_surface_status(surface_.get()));
  }
  // cairo's page group is named after the surface's number, counted over
  // the process ("surface163"); nothing refers to it.
  const std::string group = "<g id=\"surface";
  if (const size_t at = bytes_.find(group); at != std::string::npos) {
    const size_t digits = at + group.size();
    const size_t end = bytes_.find('"', digits);
    if (end != std::string::npos) bytes_.replace(digits, end - digits, "1");
  }
  const size_t svg_open = bytes_.find("<svg");
  const size_t svg_end = svg_open == std::string::npos ? svg_open : bytes_.find('>', svg_open);
  if (!title_.empty() && svg_end != std::string::npos) {
    bytes_.insert(svg_end + 1, "\n<title>" + EscapeXml(title_) + "</title>");
  }
  return std::move(bytes_);
}

void DrawAxes(Canvas& canvas, const Frame& frame, const Ticks& x_ticks, const Ticks& y_ticks,
              bool label_x) {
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
  canvas.SetColour(kGridColour);
  cairo_stroke(cr);
  cairo_rectangle(cr, crisp(r.left), crisp(r.top), std::round(r.width), std::round(r.height));
  canvas.SetColour(kAxisColour);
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

void DrawAxisLabels(Canvas& canvas, const Rect& plot, const std::string& x_label,
                    const std::string& y_label) {
  canvas.Text(x_label, plot.left + plot.width / 2, plot.bottom() + 30, kLabelFontSize, 0.5);
  canvas.Text(y_label, plot.left - 44, plot.top + plot.height / 2, kLabelFontSize, 0.5, kInkColour,
              false, -kPi / 2);
}

void DrawMarker(Canvas& canvas, Marker marker, double x, double y, double r, const Rgb& colour,
                double angle) {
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

double DrawLegend(Canvas& canvas, double x, double y, const std::vector<LegendEntry>& entries) {
  for (const LegendEntry& entry : entries) {
    DrawMarker(canvas, entry.marker, x + 8, y, 4.0, entry.colour);
    canvas.Text(entry.label, x + 20, y, kLegendFontSize);
    y += kLegendRowHeight;
  }
  return y;
}

double LegendLeft(const Rect& plot) { return plot.right() + 14; }

const char* ImageFormatExtension(ImageFormat format) {
  return format == ImageFormat::kPng ? "png" : "svg";
}

}  // namespace foa::simulation
