# foa::simulation — the simulated worlds behind `foa demo` and `foa
# experiment`: ground truth, common random numbers, scenario files (YAML),
# the demo, the paper's experiments, and their pictures (cairo). The apps
# only parse flags and print; everything here has tests.
#
# One folder, and one library, a job; each folder's include/ holds its public
# headers (foa/simulation/...), its src/ the rest, and src/internal/ the
# private headers, which are not installed. Each library uses only those
# above it in this list:
#   charts         foa::simulation_charts         the chart kit: canvas, axes, ticks,
#                                                 line charts, histograms (cairo)
#   world          foa::simulation_world          truth, noise, regions, output folders,
#                                                 progress
#   scene_drawing  foa::simulation_scene_drawing  the scene snapshot (charts, world)
#   replay         foa::simulation_replay         the replay's recorder and its page,
#                                                 replay.html (scene_drawing)
#   scenarios      foa::simulation_scenarios      the YAML scenario files of the demo and
#                                                 the experiments (world)
#   demo           foa::simulation_demo           the plane-scattered camera demo, paper
#                                                 3.5.1 (scenarios, scene_drawing, replay)
#   experiments    foa::simulation_experiments    the line and circle experiments, 3.2.3
#                                                 and 3.3.1 (scenarios, charts, replay)
#   campaigns      foa::simulation_campaigns      many seeded runs of either, in threads and
#                                                 MPI ranks, with their statistics (demo,
#                                                 experiments)
# and foa::simulation, all of them. The chart kit and the world know nothing
# of each other; nothing but demo and experiments knows foa::plugins.
find_package(yaml-cpp REQUIRED)
pkg_check_modules(FOA_CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
find_package(PNG REQUIRED)  # libpng: the charts' PNG encoder

# foa_add_simulation_library(<name> <sources>...): foa_simulation_<name>, alias
# foa::simulation_<name>, from the folder <name>.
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

set(FOA_SIMULATION_LIBRARIES charts world scene_drawing replay scenarios demo experiments
    campaigns)
foreach(library IN LISTS FOA_SIMULATION_LIBRARIES)
  add_subdirectory(${library})
endforeach()

add_library(foa_simulation INTERFACE)
add_library(foa::simulation ALIAS foa_simulation)
set_target_properties(foa_simulation PROPERTIES EXPORT_NAME simulation)
list(TRANSFORM FOA_SIMULATION_LIBRARIES PREPEND foa_simulation_ OUTPUT_VARIABLE libraries)
target_link_libraries(foa_simulation INTERFACE ${libraries})
# For the install (cmake/FoaInstall.cmake): the folders, the umbrella and
# its parts.
set(FOA_SIMULATION_LIBRARIES ${FOA_SIMULATION_LIBRARIES} PARENT_SCOPE)
set(FOA_SIMULATION_TARGETS foa_simulation ${libraries} PARENT_SCOPE)
