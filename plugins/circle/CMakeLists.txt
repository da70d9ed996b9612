# Range sensors on a circle (paper 3.3): the circle fit, the defective-region
# assignment and circle-1.42 itself.
foa_add_plugin(NAME circle
  SOURCES circle_assigner.cc circle_assignment.cc sensor_circle.cc
  DEPENDS foa_plugin_geometric
  TESTS circle_assigner_test.cc
  TEST_LIBS foa_plugin_exact foa_plugin_metrics)
