# Every benchmark of foa lives here, none in the libraries.
#  * runs/: the routines behind `foa bench` (docs/cli.md), each timing one
#    documented workload and returning its figures, linked by the command
#    line and by their tests.
#  * The Google Benchmark programs (FOA_BUILD_BENCHMARKS), run from the build
#    tree, e.g. build/bin/foa_bench, and foa_make_instance, which writes the
#    generated instances for other solvers. Figures: docs/PERFORMANCE.md.
add_library(foa_bench_runs STATIC
  runs/assign_benchmark.cc
  runs/benchmark_timing.cc
  runs/circle_benchmark.cc
  runs/city_scene.cc
  runs/line_benchmark.cc
  runs/metric_benchmark.cc
  runs/particle_filter_benchmark.cc
  runs/scale_benchmark.cc
)
target_include_directories(foa_bench_runs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(foa_bench_runs PUBLIC foa::plugins foa::filters)
foa_set_warnings(foa_bench_runs)

if(FOA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(foa_bench main.cc assigners_bench.cc builder_bench.cc metrics_bench.cc
                           naive_two_local.cc resampling_bench.cc)
  target_link_libraries(foa_bench PRIVATE foa_bench_runs benchmark::benchmark)
  foa_set_warnings(foa_bench)

  # The campaign machinery against running its cells by hand.
  add_executable(foa_campaign_bench campaign_bench.cc)
  target_link_libraries(foa_campaign_bench PRIVATE foa_bench_runs foa::simulation_campaigns
                        benchmark::benchmark)
  target_compile_definitions(foa_campaign_bench PRIVATE
    FOA_CAMPAIGN_FILE="${CMAKE_CURRENT_SOURCE_DIR}/campaign-40.yaml")
  foa_set_warnings(foa_campaign_bench)

  add_executable(foa_make_instance make_instance.cc)
  target_link_libraries(foa_make_instance PRIVATE foa::core)
  foa_set_warnings(foa_make_instance)
endif()
