# The MRPT side of scripts/compare-mrpt.sh: MRPT's CParticleFilter on the
# workload of `foa bench pf`. A project of its own, so that foa's build never
# needs MRPT.
cmake_minimum_required(VERSION 3.25)
project(foa_mrpt_comparison LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(mrpt-bayes REQUIRED)
find_package(mrpt-random REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
add_executable(mrpt_particle_filter mrpt_particle_filter.cc)
target_link_libraries(mrpt_particle_filter PRIVATE mrpt::bayes mrpt::random Eigen3::Eigen)
