# Benchmarks (Google Benchmark), separate from the tests; run them from the
# build tree, e.g. build/bin/foa_bench. Figures: docs/PERFORMANCE.md.
add_executable(foa_bench assigners_bench.cc metrics_bench.cc naive_two_local.cc)
target_link_libraries(foa_bench PRIVATE foa::plugins benchmark::benchmark)
target_include_directories(foa_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foa_set_warnings(foa_bench)

add_executable(foa_make_instance make_instance.cc)
target_link_libraries(foa_make_instance PRIVATE foa::core)
foa_set_warnings(foa_make_instance)
