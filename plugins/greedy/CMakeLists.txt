foa_add_plugin(NAME greedy SOURCES greedy_assigner.cc TESTS greedy_assigner_test.cc)
