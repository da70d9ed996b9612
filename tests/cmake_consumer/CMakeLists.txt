# A tiny project that uses an installed foa through find_package, as a user's
# tracker would. tests/CMakeLists.txt installs foa to a scratch prefix and
# builds this against it.
cmake_minimum_required(VERSION 3.25)
project(foa_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(foa REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE foa::core foa::plugins foa::simulation)

# The README's tracker program, extracted by run.sh.
add_executable(tracker ${FOA_TRACKER_SOURCE})
target_link_libraries(tracker PRIVATE foa::core foa::filters foa::plugins)
