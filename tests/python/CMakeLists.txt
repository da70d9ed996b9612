# The Python module's tests (pytest), one CTest test per file, run with the
# in-tree module (PYTHONPATH=<build>/python) and the `foa` command line they
# compare against.
set(foa_python_tests
  test_arrays.py
  test_example.py
  test_filters_planner.py
  test_gil.py
  test_memory.py
  test_metrics.py
  test_plugins.py
  test_solve.py
)
foreach(file IN LISTS foa_python_tests)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${FOA_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FOA_CLI=$<TARGET_FILE:foa_cli>;FOA_EXAMPLE_PLUGIN=$<TARGET_FILE:foa_example_plugin>;FOA_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data")
endforeach()
# Timing ratios and RSS are measured with nothing else of the suite beside.
set_tests_properties(python_test_gil python_test_memory PROPERTIES RUN_SERIAL TRUE)
