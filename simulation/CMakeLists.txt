# foa::simulation — the simulated worlds behind `foa demo` and `foa
# experiment`: ground truth, common random numbers, scenario files (YAML),
# the demo, the paper's experiments, and their pictures (cairo). The apps
# only parse flags and print; everything here has tests.
#
# Four libraries, one per concern, so a test links what it needs:
#   foa_simulation_world       truth, noise, regions, output folders, YAML access
#   foa_simulation_pictures    PNG/SVG snapshots, charts, histograms
#   foa_simulation_demo        the plane-scattered camera demo (paper 3.5.1)
#   foa_simulation_experiment  the line and circle experiments (3.2.3, 3.3.1)
# and foa::simulation, all four.
find_package(yaml-cpp REQUIRED)
pkg_check_modules(FOA_CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)

function(foa_add_simulation_library name)
  add_library(foa_simulation_${name} ${ARGN})
  add_library(foa::simulation_${name} ALIAS foa_simulation_${name})
  set_target_properties(foa_simulation_${name} PROPERTIES EXPORT_NAME simulation_${name})
  target_include_directories(foa_simulation_${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  foa_set_warnings(foa_simulation_${name})
endfunction()

foa_add_simulation_library(world
  src/common_random_numbers.cc
  src/output_folder.cc
  src/progress.cc
  src/region.cc
  src/trajectory.cc
  src/yaml_reader.cc)
target_link_libraries(foa_simulation_world PUBLIC foa::core foa::io PRIVATE yaml-cpp)

foa_add_simulation_library(pictures src/pictures.cc)
target_link_libraries(foa_simulation_pictures PUBLIC foa_simulation_world
                      PRIVATE PkgConfig::FOA_CAIRO)

# The default demo scenario is compiled in from scenarios/demo.yaml, so the
# binary and the shipped file cannot disagree.
set(FOA_DEFAULT_SCENARIO ${PROJECT_SOURCE_DIR}/scenarios/demo.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FOA_DEFAULT_SCENARIO})
file(READ ${FOA_DEFAULT_SCENARIO} FOA_DEFAULT_SCENARIO_TEXT)
configure_file(src/default_scenario.cc.in ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cc @ONLY)

foa_add_simulation_library(demo
  src/demo_scenario.cc
  ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cc
  src/demo.cc
  src/demo_report.cc)
target_link_libraries(foa_simulation_demo
  PUBLIC foa_simulation_world foa_simulation_pictures foa::filters foa::plugins
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

foa_add_simulation_library(experiment
  src/experiment.cc
  src/experiment_circle.cc
  src/experiment_line.cc
  src/experiment_rules.cc
  src/experiment_scenario.cc)
target_link_libraries(foa_simulation_experiment
  PUBLIC foa_simulation_world foa_simulation_pictures foa::filters foa::plugins
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)

add_library(foa_simulation INTERFACE)
add_library(foa::simulation ALIAS foa_simulation)
set_target_properties(foa_simulation PROPERTIES EXPORT_NAME simulation)
target_link_libraries(foa_simulation INTERFACE foa_simulation_world foa_simulation_pictures
                      foa_simulation_demo foa_simulation_experiment)
