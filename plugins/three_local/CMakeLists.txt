foa_add_plugin(NAME three_local
  SOURCES three_local_assigner.cc
  DEPENDS foa_plugin_greedy foa_plugin_two_local
  TESTS three_local_assigner_test.cc)
