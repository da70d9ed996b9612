foa_add_plugin(NAME metrics
  SOURCES bearing_gdop_metric.cc expected_posterior_metric.cc line_of_sight_sums.cc
          particle_expected_metric.cc posterior_metrics.cc range_gdop_metric.cc stereo_metric.cc
  PRIVATE_DEPENDS hwy::hwy
  TESTS metrics_test.cc covariance_metrics_test.cc line_of_sight_sums_test.cc
  TEST_LIBS hwy::hwy)
# The SIMD kernel gives the same bits on every instruction set only if no
# multiply and add are fused (line_of_sight_sums.h).
set_source_files_properties(line_of_sight_sums.cc PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>")
