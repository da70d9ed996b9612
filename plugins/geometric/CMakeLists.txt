foa_add_plugin(geometric benchmark_timing.cc precondition.cc sensor_triple.cc)
