# The Python module `import foa` (docs/python.md): the C++ bindings in src/
# (pybind11), built as foa/_foa*.so beside the package's Python files in
# <build>/python, so that PYTHONPATH=<build>/python imports it in-tree;
# `cmake --install` puts the package in the prefix's site-packages.
#
# It needs Python's headers, numpy and pybind11 (Debian python3-dev,
# python3-numpy, pybind11-dev: scripts/install-deps.sh). Without them the
# module is skipped with a message, never a broken build.
set(foa_python_given "${Python3_EXECUTABLE}")
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
# A python3 earlier in PATH (pyenv, a virtualenv) may lack numpy while
# Debian's, where install-deps.sh put it, has it.
if(NOT Python3_FOUND AND NOT foa_python_given AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
endif()
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "foa: the Python module is skipped: it needs Python 3 with its headers and "
                 "numpy, and pybind11 (python3-dev, python3-numpy, pybind11-dev: "
                 "scripts/install-deps.sh); -DPython3_EXECUTABLE=... picks an interpreter")
  set(FOA_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "foa: the Python module, for ${Python3_EXECUTABLE} (${Python3_VERSION})")
set(FOA_PYTHON_MODULE ON PARENT_SCOPE)
set(FOA_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

set(foa_python_dir ${PROJECT_BINARY_DIR}/python)
# NO_EXTRAS: no link-time optimisation of the whole library at every link.
pybind11_add_module(foa_python MODULE NO_EXTRAS
  src/module.cc
  src/arrays.cc
  src/filters.cc
  src/instances.cc
  src/planner.cc
  src/python_metric.cc
  src/registries.cc
  src/solve.cc
)
set_target_properties(foa_python PROPERTIES
  OUTPUT_NAME _foa
  LIBRARY_OUTPUT_DIRECTORY ${foa_python_dir}/foa)
target_link_libraries(foa_python PRIVATE foa::io foa::filters foa::plugins)
foa_set_warnings(foa_python)

# The package's Python files, copied beside the module whenever they change.
set(foa_python_files foa/__init__.py foa/bench.py)
foreach(file IN LISTS foa_python_files)
  add_custom_command(OUTPUT ${foa_python_dir}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${file}
                             ${foa_python_dir}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  list(APPEND foa_python_outputs ${foa_python_dir}/${file})
endforeach()
add_custom_target(foa_python_files ALL DEPENDS ${foa_python_outputs})
add_dependencies(foa_python foa_python_files)

# PREFIX/lib/python3.X/site-packages, the interpreter's own layout under a
# prefix (FOA_PYTHON_INSTALL_DIR overrides it).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', {'platbase': '.', 'base': '.'}))"
  OUTPUT_VARIABLE foa_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REGEX REPLACE "^\\./" "" foa_python_site "${foa_python_site}")
set(FOA_PYTHON_INSTALL_DIR ${foa_python_site} CACHE STRING
    "Where `cmake --install` puts the foa Python package, relative to the prefix")
install(TARGETS foa_python LIBRARY DESTINATION ${FOA_PYTHON_INSTALL_DIR}/foa)
install(FILES ${foa_python_files} DESTINATION ${FOA_PYTHON_INSTALL_DIR}/foa)
