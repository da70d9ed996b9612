# The test suite mirrors the components: core/, filters/, plugins/, io/, apps/,
# bench/; replay/ tests the replay page in JavaScript (Node and Chromium).
add_subdirectory(core)
add_subdirectory(filters)
add_subdirectory(plugins)
add_subdirectory(simulation)
add_subdirectory(io)
add_subdirectory(apps)
add_subdirectory(bench)
if(TARGET foa_cli)
  add_subdirectory(replay)
endif()
if(FOA_PYTHON_MODULE)
  add_subdirectory(python)
endif()

# The installed package works for a consumer project (STYLE.md §8).
add_test(NAME cmake_consumer
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cmake_consumer/run.sh ${PROJECT_BINARY_DIR})
