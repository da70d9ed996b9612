# foa::plugins — the built-in metrics and assigners, one folder each, and
# Builtins() (include/foa/plugins/builtins.h), the one place that lists them.
#
# Each folder declares its library, public headers, tests and installation
# with one foa_add_plugin() call (cmake/FoaAddPlugin.cmake), so a test of one
# algorithm links only that algorithm. Every folder with a CMakeLists.txt is
# added: a new plugin is a new folder plus its line in builtins.cc.
include(FoaAddPlugin)

file(GLOB plugin_folders LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder IN LISTS plugin_folders)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

add_library(foa_plugins builtins.cc)
add_library(foa::plugins ALIAS foa_plugins)
set_target_properties(foa_plugins PROPERTIES EXPORT_NAME plugins)
target_include_directories(foa_plugins PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
get_property(plugin_targets GLOBAL PROPERTY FOA_PLUGIN_TARGETS)
target_link_libraries(foa_plugins PUBLIC foa::core ${plugin_targets})
foa_set_warnings(foa_plugins)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
