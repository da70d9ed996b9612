# foa::filters — motion and measurement models, the per-target filters
# (KF, EKF, UKF, particle filter) and Ceres triangulation; namespace
# foa::filters. Their beliefs feed the error metrics.
add_library(foa_filters
  # models and filters
  src/extended_kalman_filter.cc
  src/filter.cc
  src/filter_bank.cc
  src/filter_factory.cc
  src/gaussian_filter.cc
  src/internal/particle_kernels.cc
  src/internal/random.cc
  src/internal/stacked_measurements.cc
  src/kalman_filter.cc
  src/measurement.cc
  src/motion_model.cc
  src/particle_filter.cc
  src/resampling.cc
  src/unscented_kalman_filter.cc
  # triangulation
  src/triangulation.cc
)
add_library(foa::filters ALIAS foa_filters)
set_target_properties(foa_filters PROPERTIES EXPORT_NAME filters OUTPUT_NAME foa_filters)
target_include_directories(foa_filters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# src: Highway includes the SIMD kernels again per instruction set, by
# their path from there.
target_include_directories(foa_filters PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(foa_filters PUBLIC foa::core PRIVATE Ceres::ceres hwy::hwy)
foa_set_warnings(foa_filters)
# models and filters: the particle filter's SIMD kernels give the same bits
# on every instruction set only if no multiply and add are fused
# (internal/particle_kernels.h).
set_source_files_properties(src/internal/particle_kernels.cc PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>")
