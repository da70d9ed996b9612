# The pictures of a run: scene snapshots, line charts, histograms (cairo).
foa_add_simulation_library(charts src/canvas.cc)
target_link_libraries(foa_simulation_charts PUBLIC foa_simulation_world
                      PRIVATE PkgConfig::FOA_CAIRO)
