foa_add_plugin(NAME line_greedy
  SOURCES line_greedy_assigner.cc
  DEPENDS foa_plugin_line
  TESTS line_greedy_assigner_test.cc
  TEST_LIBS foa_plugin_exact foa_plugin_metrics)
