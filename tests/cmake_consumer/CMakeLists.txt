# A tiny project that uses an installed foa through find_package, as a user's
# tracker would. tests/CMakeLists.txt installs foa to a scratch prefix and
# builds this against it (run.sh).
cmake_minimum_required(VERSION 3.25)
project(foa_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(foa REQUIRED)
find_package(GTest REQUIRED)
enable_testing()
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE foa::core foa::plugins foa::simulation)

# The README's tracker program, extracted by run.sh.
add_executable(tracker ${FOA_TRACKER_SOURCE})
target_link_libraries(tracker PRIVATE foa::core foa::filters foa::plugins)

# docs/plugins.md's C++ blocks, extracted by run.sh into
# FOA_DOC_EXAMPLES_DIR, each a whole file built alone, as its code says it
# is meant to be used:
#  * a plugin (FOA_DECLARE_PLUGIN) is built as that page says, and
#    plugin_host loads it and runs the conformance kits on what it adds;
#  * a file of GoogleTest TESTs is a test, run;
#  * a program (main) is run where the scene.json it reads is, a copy of
#    FOA_DOC_SCENE;
#  * anything else is compiled.
add_executable(plugin_host plugin_host.cc)
target_link_libraries(plugin_host PRIVATE foa::core foa::plugins foa::plugin_loader GTest::gtest)
configure_file(${FOA_DOC_SCENE} ${CMAKE_CURRENT_BINARY_DIR}/scene.json COPYONLY)
file(GLOB doc_examples ${FOA_DOC_EXAMPLES_DIR}/*.cc)
foreach(source IN LISTS doc_examples)
  get_filename_component(name ${source} NAME_WE)
  file(READ ${source} code)
  if(code MATCHES "FOA_DECLARE_PLUGIN\\(")
    add_library(${name} MODULE ${source})
    target_link_libraries(${name} PRIVATE foa::core)
    set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
    target_link_options(${name} PRIVATE LINKER:--exclude-libs,ALL)
    add_test(NAME ${name} COMMAND plugin_host $<TARGET_FILE:${name}>)
  elseif(code MATCHES "\nTEST\\(")
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE foa::core GTest::gtest_main)
    add_test(NAME ${name} COMMAND ${name})
  elseif(code MATCHES "\nint main\\(")
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE foa::core foa::plugins foa::io)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  else()
    add_library(${name} OBJECT ${source})
    target_link_libraries(${name} PRIVATE foa::core)
  endif()
endforeach()

# The chart kit alone, as a program that only draws charts links it.
add_executable(charts_only charts_only.cc)
target_link_libraries(charts_only PRIVATE foa::simulation_charts)
add_test(NAME charts_only COMMAND charts_only)
