# The scene snapshot: sensors, occluders, targets and tracks of one step,
# drawn with the chart kit.
foa_add_simulation_library(scene_drawing src/scene_snapshot.cc src/scene_view.cc)
target_link_libraries(foa_simulation_scene_drawing
  PUBLIC foa_simulation_charts foa_simulation_world foa::core)
