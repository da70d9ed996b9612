# Cameras on a line (paper 3.2): the line fit and the Table 1 / Lemma 4
# arithmetic every line assigner shares, and line-2approx itself.
foa_add_plugin(NAME line
  SOURCES ascending_order.cc camera_line.cc line_assignment.cc line_two_approx_assigner.cc
  DEPENDS foa_plugin_geometric
  TESTS line_two_approx_assigner_test.cc
  TEST_LIBS foa_plugin_exact foa_plugin_metrics)
