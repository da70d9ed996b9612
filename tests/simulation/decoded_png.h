// Decoded PNGs for the picture tests (charts_test.cc, scene_snapshot_test.cc):
// a PNG is read back with cairo and probed pixel by pixel at places computed
// by hand from the documented layout (foa/simulation/chart_style.h).
#pragma once

#include <cairo.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "foa/simulation/chart_style.h"

namespace foa::simulation {

// A decoded PNG, read pixel by pixel.
class DecodedPng {
 public:
  explicit DecodedPng(const std::string& png) {
    struct Reader {
      const std::string* bytes;
      size_t offset = 0;
    } reader{&png};
    const auto read = [](void* closure, unsigned char* data, unsigned int length) {
      Reader* r = static_cast<Reader*>(closure);
      if (r->bytes->size() - r->offset < length) return CAIRO_STATUS_READ_ERROR;
      std::memcpy(data, r->bytes->data() + r->offset, length);
      r->offset += length;
      return CAIRO_STATUS_SUCCESS;
    };
    surface_.reset(cairo_image_surface_create_from_png_stream(read, &reader));
    status_ = cairo_surface_status(surface_.get());
    cairo_surface_flush(surface_.get());
  }

  bool ok() const { return status_ == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_.get()); }
  int height() const { return cairo_image_surface_get_height(surface_.get()); }

  // 8-bit red, green, blue of pixel (x, y); every pixel is opaque, so
  // cairo's premultiplied storage holds the plain colour.
  std::array<int, 3> At(int x, int y) const {
    const unsigned char* row = cairo_image_surface_get_data(surface_.get()) +
                               y * cairo_image_surface_get_stride(surface_.get());
    uint32_t pixel;
    std::memcpy(&pixel, row + 4 * x, sizeof pixel);
    return {static_cast<int>((pixel >> 16) & 255), static_cast<int>((pixel >> 8) & 255),
            static_cast<int>(pixel & 255)};
  }

 private:
  struct Deleter {
    void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
  };
  std::unique_ptr<cairo_surface_t, Deleter> surface_;
  cairo_status_t status_ = CAIRO_STATUS_NULL_POINTER;
};

// Pixel (x, y) is `colour`, give or take 2 of 255 per channel (cairo's
// rounding through 16 bits).
inline ::testing::AssertionResult HasColour(const DecodedPng& image, double x, double y,
                                            const Rgb& colour) {
  const int px = static_cast<int>(std::floor(x)), py = static_cast<int>(std::floor(y));
  const std::array<int, 3> got = image.At(px, py);
  const std::array<int, 3> want = {static_cast<int>(std::lround(colour.r * 255)),
                                   static_cast<int>(std::lround(colour.g * 255)),
                                   static_cast<int>(std::lround(colour.b * 255))};
  for (int c = 0; c < 3; ++c) {
    if (std::abs(got[c] - want[c]) > 2) {
      return ::testing::AssertionFailure()
             << "pixel (" << px << ", " << py << ") is rgb(" << got[0] << ", " << got[1] << ", "
             << got[2] << "), want rgb(" << want[0] << ", " << want[1] << ", " << want[2] << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

// How many pixels of the rectangle [x0, x1) x [y0, y1) are not the
// background colour (text, lines, bars).
inline int InkedPixels(const DecodedPng& image, int x0, int y0, int x1, int y1) {
  int inked = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) inked += !HasColour(image, x, y, kBackgroundColour);
  }
  return inked;
}

}  // namespace foa::simulation
