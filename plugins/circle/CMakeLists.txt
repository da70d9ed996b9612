# Range sensors on a circle (paper 3.3): the circle fit, the defective-region
# assignment and circle-1.42 itself.
foa_add_plugin(circle
  circle_assigner.cc
  circle_assignment.cc
  sensor_circle.cc
)
target_link_libraries(foa_plugin_circle PUBLIC foa_plugin_geometric)
