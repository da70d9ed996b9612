# models and filters
foa_add_test(NAME motion_model_test SOURCES motion_model_test.cc LIBS foa::filters)
foa_add_test(NAME measurement_test SOURCES measurement_test.cc LIBS foa::filters)
foa_add_test(NAME resampling_test SOURCES resampling_test.cc LIBS foa::filters)
foa_add_test(NAME kalman_filter_test SOURCES kalman_filter_test.cc LIBS foa::filters)
foa_add_test(NAME extended_kalman_filter_test SOURCES extended_kalman_filter_test.cc
             LIBS foa::filters)
foa_add_test(NAME unscented_kalman_filter_test SOURCES unscented_kalman_filter_test.cc
             LIBS foa::filters)
foa_add_test(NAME particle_filter_test SOURCES particle_filter_test.cc LIBS foa::filters)
foa_add_test(NAME filter_factory_test SOURCES filter_factory_test.cc LIBS foa::filters)
foa_add_test(NAME filter_conformance_test SOURCES filter_conformance_test.cc LIBS foa::filters)
# The particle filter's private pieces: its generator and SIMD kernels.
foreach(name random_test particle_kernels_test)
  foa_add_test(NAME ${name} SOURCES ${name}.cc LIBS foa::filters)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/filters/src)
endforeach()

# triangulation
foa_add_test(NAME triangulation_test SOURCES triangulation_test.cc LIBS foa::filters)
foa_add_test(NAME filter_bank_test SOURCES filter_bank_test.cc LIBS foa::filters)
