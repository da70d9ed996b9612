// Canvas: the drawing surface of the chart kit — one cairo surface that
// becomes the PNG or SVG bytes of one picture — and the pieces every
// picture is made of: the plot rectangle of chart_style.h, a Frame from data
// to pixels, axes with their grid and tick labels, markers and a legend.
// The line chart and the histograms (charts.h) and the scene snapshot
// (scene_snapshot.h) are drawn with these alone; a new kind of picture is
// too.
//
//   Canvas canvas(ImageFormat::kPng, {900, 700});
//   const Rect plot = canvas.PlotRect();
//   const Ticks y = NiceAxis(0.0, 12.0, MaxIntervals(plot.height, 60.0));
//   const Frame frame{plot, 0.0, 10.0, y.values.front(), y.values.back()};
//   DrawAxes(canvas, frame, NiceTicks(0.0, 10.0, MaxIntervals(plot.width)), y);
//   DrawAxisLabels(canvas, plot, "step", "tracks");
//   DrawMarker(canvas, Marker::kDot, frame.X(4.0), frame.Y(7.0), 3.0, PaletteColour(0));
//   canvas.Title("Tracks");
//   DrawLegend(canvas, LegendLeft(plot), plot.top + 8, {{"greedy", PaletteColour(0),
//   Marker::kDot}}); std::string png = canvas.Finish();
//
// Pixel coordinates are cairo's: x to the right, y down, (0, 0) the top-left
// corner; a Frame turns data (y up) into them. Text uses the "sans-serif"
// face of the cairo toy font API; a machine without fonts gets cairo's
// built-in fallback glyphs. An SVG carries the title as its <title> element
// (cairo writes glyphs as paths). The same drawing gives the same bytes,
// whatever was drawn before or beside it: cairo names an SVG's page group
// after a surface number counted over the process, and Finish() names it
// surface1.
//
// Warnings:
//  1. A size below 100 is a programming error (FOA_CHECK throws
//     foa::InvariantError); cairo's failures (out of memory, a size cairo
//     cannot hold, text that is not UTF-8) throw std::runtime_error with
//     cairo's status string, from the constructor or Finish().
//  2. cairo draws whatever coordinates it gets, but its cost grows with
//     them: callers clip geometry that may lie far outside the plot (as
//     scene_snapshot.cc does) before handing it over.
//  3. One Canvas is one thread's; separate canvases are independent.
#pragma once

#include <cairo.h>

#include <memory>
#include <string>
#include <vector>

#include "foa/simulation/chart_style.h"
#include "foa/simulation/image_format.h"

namespace foa::simulation {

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
int MaxIntervals(double pixels, double pixels_per_interval = 80.0);

// A cairo surface and context for one picture; Finish() returns its bytes.
class Canvas {
 public:
  // A blank picture in the background colour, round joins and caps.
  Canvas(ImageFormat format, PictureSize size);
  Canvas(const Canvas&) = delete;  // cairo holds &bytes_
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_.get(); }

  // The plot rectangle of chart_style.h.
  Rect PlotRect() const;

  void SetColour(const Rgb& colour, double alpha = 1.0);

  // Text whose baseline is about 0.36 size below y (so it is centred on y),
  // starting `align` (0 left, 0.5 centre, 1 right) of its width left of x,
  // turned by `angle` (rad, clockwise on the page) about (x, y).
  void Text(const std::string& text, double x, double y, double size, double align = 0.0,
            const Rgb& colour = kInkColour, bool bold = false, double angle = 0.0);

  // The title, centred over the plot; an SVG also gets it as <title>.
  void Title(const std::string& title);

  // The picture's bytes; the canvas is spent.
  std::string Finish();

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

// Grid lines at the ticks, the frame, and the tick labels (x labels below
// only when label_x).
void DrawAxes(Canvas& canvas, const Frame& frame, const Ticks& x_ticks, const Ticks& y_ticks,
              bool label_x = true);

// The x label under `plot`, the y label turned up along its left side.
void DrawAxisLabels(Canvas& canvas, const Rect& plot, const std::string& x_label,
                    const std::string& y_label);

enum class Marker { kNone, kLine, kDot, kSquare, kTriangle, kCross, kPatch };

// A marker of radius r centred on (x, y); a triangle points along `angle`
// (rad, counter-clockwise on the page).
void DrawMarker(Canvas& canvas, Marker marker, double x, double y, double r, const Rgb& colour,
                double angle = 0.0);

struct LegendEntry {
  std::string label;
  Rgb colour = kInkColour;
  Marker marker = Marker::kNone;  // kNone: a plain line of text
};

// Entries one per row from (x, y) down, in the legend column; returns the y
// below the last.
double DrawLegend(Canvas& canvas, double x, double y, const std::vector<LegendEntry>& entries);

// The left edge of the legend column right of `plot`.
double LegendLeft(const Rect& plot);

}  // namespace foa::simulation
