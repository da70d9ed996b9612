# The scenario files: the demo's (demo_scenario.h), the experiments'
# (experiment_scenario.h) and the campaigns' (campaign_file.h), read through one located YAML reader
# (src/internal/yaml_reader.h), with the scattered cameras and targets drawn
# from the file's seed. Nothing here runs or draws a scenario.
#
# The default demo scenario is compiled in from scenarios/demo.yaml, so the
# binary and the shipped file cannot disagree.
set(FOA_DEFAULT_SCENARIO ${PROJECT_SOURCE_DIR}/scenarios/demo.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FOA_DEFAULT_SCENARIO})
file(READ ${FOA_DEFAULT_SCENARIO} FOA_DEFAULT_SCENARIO_TEXT)
configure_file(src/default_scenario.cc.in ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cc @ONLY)

foa_add_simulation_library(scenarios
  src/demo_scenario.cc
  ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cc
  src/experiment_scenario.cc
  src/campaign_file.cc
  src/yaml_reader.cc)
target_link_libraries(foa_simulation_scenarios
  PUBLIC foa_simulation_world foa::core foa::io foa::filters PRIVATE yaml-cpp)
