// The canvas's PNG encoder: an opaque cairo image (CAIRO_FORMAT_RGB24) as an
// 8-bit RGB PNG, through libpng's simplified writer in its fast mode (no
// row filters, zlib level 3). On the demo's pictures that is 2-3 times
// faster than cairo's own writer (zlib level 6 with every row filter
// tried), and no larger: the city scene 323 KB in 12 ms against 387 KB in
// 33 ms (docs/PERFORMANCE.md).
//
//   std::string png = foa::simulation::internal::EncodeRgb24Png(surface);
//
// Throws std::runtime_error naming libpng's message if it fails, and
// std::invalid_argument for a surface that is not an RGB24 image.
#pragma once

#include <cairo.h>

#include <string>

namespace foa::simulation::internal {

std::string EncodeRgb24Png(cairo_surface_t* surface);

}  // namespace foa::simulation::internal
