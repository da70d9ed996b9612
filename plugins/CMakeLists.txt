# foa::plugins — the built-in metrics and assigners, one folder each, and
# RegisterBuiltins(), the one place that lists them.
#
# Each folder is its own small library (foa_plugin_<folder>), so a test of
# one algorithm links only that algorithm.
function(foa_add_plugin name)
  add_library(foa_plugin_${name} STATIC ${ARGN})
  add_library(foa::plugin_${name} ALIAS foa_plugin_${name})
  set_target_properties(foa_plugin_${name} PROPERTIES EXPORT_NAME plugin_${name})
  target_include_directories(foa_plugin_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/plugins>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/foa/plugins>)
  target_link_libraries(foa_plugin_${name} PUBLIC foa::core)
  foa_set_warnings(foa_plugin_${name})
endfunction()

add_subdirectory(metrics)
add_subdirectory(greedy)
add_subdirectory(two_local)
add_subdirectory(three_local)
add_subdirectory(exact)
add_subdirectory(lagrangian)
add_subdirectory(geometric)
add_subdirectory(line)
add_subdirectory(line_greedy)
add_subdirectory(match_assign)
add_subdirectory(line_ptas)
add_subdirectory(circle)
add_subdirectory(loader)
add_subdirectory(example_plugin)

add_library(foa_plugins builtins.cc)
add_library(foa::plugins ALIAS foa_plugins)
set_target_properties(foa_plugins PROPERTIES EXPORT_NAME plugins)
target_include_directories(foa_plugins PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/plugins>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/foa/plugins>)
target_link_libraries(foa_plugins PUBLIC foa::core
  foa_plugin_metrics foa_plugin_greedy foa_plugin_two_local foa_plugin_three_local
  foa_plugin_exact foa_plugin_lagrangian
  foa_plugin_line foa_plugin_line_greedy foa_plugin_match_assign foa_plugin_line_ptas
  foa_plugin_circle)
foa_set_warnings(foa_plugins)
