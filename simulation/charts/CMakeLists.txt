# The chart kit: a cairo canvas with axes, ticks, markers and legends, and
# the line chart and histograms drawn on it. It needs cairo, libpng (its
# PNG encoder) and foa/check.h, nothing of scenes or runs.
foa_add_simulation_library(charts src/canvas.cc src/charts.cc src/internal/png_encoder.cc)
target_link_libraries(foa_simulation_charts PUBLIC PkgConfig::FOA_CAIRO PRIVATE foa::core PNG::PNG)
