foa_add_plugin(greedy greedy_assigner.cc)
