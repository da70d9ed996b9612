# The plane-scattered camera demo (paper 3.5.1, `foa demo`). It still reads
# the scenarios' private YAML reader.
foa_add_simulation_library(demo src/demo.cc src/demo_report.cc)
target_include_directories(foa_simulation_demo PRIVATE ${PROJECT_SOURCE_DIR}/simulation/scenarios/src)
target_link_libraries(foa_simulation_demo
  PUBLIC foa_simulation_scenarios foa_simulation_charts foa_simulation_world foa::filters
         foa::plugins
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
