foa_add_plugin(geometric huge_page_allocator.cc precondition.cc sensor_triple.cc)
