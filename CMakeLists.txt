cmake_minimum_required(VERSION 3.25)
project(foa VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Focus of attention: assigning sensor pairs to targets")

# Tests and benchmarks default ON only when foa is the top-level project, so
# a parent project that add_subdirectory()s foa builds just the libraries.
set(FOA_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(FOA_BUILD_TESTS "Build the foa test suite" ${FOA_IS_TOP_LEVEL})
option(FOA_BUILD_BENCHMARKS "Build the foa benchmarks" ${FOA_IS_TOP_LEVEL})
option(FOA_BUILD_APPS "Build the foa command line" ${FOA_IS_TOP_LEVEL})
# libFuzzer harnesses (fuzz/); clang only, scripts/fuzz.sh sets it.
option(FOA_BUILD_FUZZERS "Build the libFuzzer harnesses" OFF)
option(FOA_BUILD_PYTHON "Build the Python module (skipped without Python or pybind11)"
       ${FOA_IS_TOP_LEVEL})
# `foa campaign` across the ranks of an MPI job (simulation/campaigns/);
# without MPI, or with this off, a campaign runs in one process.
option(FOA_WITH_MPI "Share campaign cells across MPI ranks when MPI is found" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(FoaWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(Ceres 2.1 REQUIRED)
find_package(hwy 1.0 REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB 2021 REQUIRED)  # oneTBB: the one thread pool (foa/parallel.h)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FOA_CBC REQUIRED IMPORTED_TARGET cbc)
find_package(Boost 1.74 REQUIRED)  # Boost.Math, headers only: the campaigns' Student's t
set(FOA_MPI OFF)  # whether the campaigns have their MPI module (simulation/campaigns/)
if(FOA_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  set(FOA_MPI ${MPI_CXX_FOUND})
endif()

# Test support comes first: each plugin folder declares its own tests.
if(FOA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(FoaAddTest)
endif()

add_subdirectory(libfoa)
add_subdirectory(filters)
add_subdirectory(plugins)
add_subdirectory(simulation)
# The benchmark routines behind `foa bench`, and (FOA_BUILD_BENCHMARKS) the
# Google Benchmark programs.
if(FOA_BUILD_APPS OR FOA_BUILD_TESTS OR FOA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(FOA_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(apps)
endif()
if(FOA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(FOA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FOA_BUILD_TESTS OR FOA_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(FoaInstall)
