foa_add_test(NAME bench_runs_test SOURCES bench_runs_test.cc LIBS foa_bench_runs)
