foa_add_plugin(NAME two_local
  SOURCES two_local_assigner.cc disjoint_pair_finder.cc
  DEPENDS foa_plugin_greedy
  TESTS two_local_assigner_test.cc)
