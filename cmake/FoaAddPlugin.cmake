# foa_add_plugin(NAME <folder> SOURCES <file>...
#                [DEPENDS <target>...] [PRIVATE_DEPENDS <target>...]
#                [TESTS <file>...] [TEST_LIBS <target>...])
#
# Declares, in the plugin's own folder, everything about a built-in plugin:
#  * the library foa_plugin_<folder> (alias foa::plugin_<folder>), linked to
#    foa::core, to DEPENDS publicly and to PRIVATE_DEPENDS privately, and
#    linked into the umbrella foa::plugins;
#  * its public headers, <folder>/include/foa/plugins/<folder>/*.h, spelled
#    "foa/plugins/<folder>/x.h" in this tree and once installed; private
#    headers stay beside the sources, spelled "<folder>/x.h", and are
#    neither installed nor visible to consumers;
#  * its tests: each file of TESTS (in <folder>/tests/) is one GoogleTest
#    program named after the file, linked to the plugin and TEST_LIBS, and
#    able to include the plugin's private headers;
#  * its installation, and its place in the package's plugins component
#    (the global property FOA_PLUGIN_TARGETS, read by FoaInstall.cmake).
function(foa_add_plugin)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPENDS;PRIVATE_DEPENDS;TESTS;TEST_LIBS" ${ARGN})
  set(target foa_plugin_${ARG_NAME})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(foa::plugin_${ARG_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME plugin_${ARG_NAME})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
  target_link_libraries(${target} PUBLIC foa::core ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  foa_set_warnings(${target})
  set_property(GLOBAL APPEND PROPERTY FOA_PLUGIN_TARGETS ${target})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()

  if(FOA_BUILD_TESTS)
    foreach(test_source IN LISTS ARG_TESTS)
      get_filename_component(test_name ${test_source} NAME_WE)
      foa_add_test(NAME ${test_name} SOURCES tests/${test_source} LIBS ${target} ${ARG_TEST_LIBS})
      target_include_directories(${test_name} PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
    endforeach()
  endif()
endfunction()
