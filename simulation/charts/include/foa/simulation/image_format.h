// ImageFormat and PictureSize: what every picture of the chart kit
// (charts.h) and of the scene drawing (scene_snapshot.h) is rendered as —
// PNG or SVG bytes of a given size, which an OutputFolder then writes under
// "<name>." + ImageFormatExtension(format).
//
//   for (ImageFormat format : {ImageFormat::kPng, ImageFormat::kSvg}) {
//     out.Add(std::string("errors.") + ImageFormatExtension(format),
//             RenderHistograms(histograms, format, {1200, 800}));
//   }
//
// Warnings:
//  1. A size below 100 on either side is a programming error: the renderers
//     FOA_CHECK it (foa::InvariantError).
#pragma once

namespace foa::simulation {

enum class ImageFormat { kPng, kSvg };

// "png" or "svg" (the file extension).
const char* ImageFormatExtension(ImageFormat format);

struct PictureSize {
  int width = 900;   // pixels (PNG) or points (SVG), >= 100
  int height = 700;  // >= 100
};

}  // namespace foa::simulation
