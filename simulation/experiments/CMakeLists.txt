# The paper's line and circle experiments (3.2.3, 3.3.1, `foa experiment`),
# with their scenario readers, which still use the scenarios' private YAML
# reader.
foa_add_simulation_library(experiments
  src/experiment.cc
  src/experiment_circle.cc
  src/experiment_line.cc
  src/experiment_rules.cc
  src/experiment_scenario.cc)
target_include_directories(foa_simulation_experiments
  PRIVATE ${PROJECT_SOURCE_DIR}/simulation/scenarios/src)
target_link_libraries(foa_simulation_experiments
  PUBLIC foa_simulation_scenarios foa_simulation_charts foa_simulation_world foa::filters
         foa::plugins
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
