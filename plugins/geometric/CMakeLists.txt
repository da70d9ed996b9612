foa_add_plugin(geometric precondition.cc sensor_triple.cc)
