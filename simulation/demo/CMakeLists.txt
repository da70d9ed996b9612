# The plane-scattered camera demo (paper 3.5.1, `foa demo`): its input
# checks (demo_checks.cc), its worlds' tracking loop and thread lanes
# (demo.cc), and its report (demo_report.cc: the CSV, the JSON, the table,
# the pictures and the replay).
foa_add_simulation_library(demo src/demo.cc src/demo_checks.cc src/demo_report.cc)
target_link_libraries(foa_simulation_demo
  PUBLIC foa_simulation_scenarios foa_simulation_scene_drawing foa_simulation_replay
         foa_simulation_charts
         foa_simulation_world foa::filters foa::plugins
  PRIVATE nlohmann_json::nlohmann_json)
