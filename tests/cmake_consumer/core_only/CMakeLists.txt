# A program of foa's core alone: run.sh configures it with Ceres, Highway
# and yaml-cpp disabled and pkg-config finding nothing, so it proves the core
# component needs none of the other components' dependencies.
cmake_minimum_required(VERSION 3.25)
project(foa_core_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(foa REQUIRED COMPONENTS core)
if(TARGET foa::filters OR TARGET foa::plugins OR TARGET foa::simulation)
  message(FATAL_ERROR "find_package(foa COMPONENTS core) imported other components")
endif()
add_executable(core_consumer main.cc)
target_link_libraries(core_consumer PRIVATE foa::core foa::io)
