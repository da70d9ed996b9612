foa_add_plugin(NAME line_ptas
  SOURCES edge_type_matrices.cc line_ptas_assigner.cc
  DEPENDS foa_plugin_line
  TESTS line_ptas_assigner_test.cc
  TEST_LIBS foa_plugin_exact foa_plugin_metrics)
