// The chart kit alone (foa::simulation_charts): a program that draws a line
// chart links no scene, scenario or run. The PNG starts with its signature
// and holds the 300 x 200 picture asked for (IHDR, bytes 16 to 23).
#include <cstdio>
#include <string>

#include "foa/simulation/charts.h"

int main() {
  foa::simulation::LineChart chart;
  chart.title = "Tracks";
  chart.series = {{"greedy", {1, 3, 2, 4}}};
  const std::string png =
      foa::simulation::RenderLineChart(chart, foa::simulation::ImageFormat::kPng, {300, 200});
  const auto big_endian = [&png](int at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  const bool ok = png.size() > 24 && png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
                  big_endian(16) == 300 && big_endian(20) == 200;
  std::printf("%s: %zu bytes\n", ok ? "ok" : "not a 300 x 200 PNG", png.size());
  return ok ? 0 : 1;
}
