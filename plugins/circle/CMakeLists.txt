# Range sensors on a circle (paper 3.3): the circle fit, the defective-region
# assignment, circle-1.42 itself, and its benchmark routine.
foa_add_plugin(circle
  circle_assigner.cc
  circle_assignment.cc
  circle_benchmark.cc
  sensor_circle.cc
)
target_link_libraries(foa_plugin_circle PUBLIC foa_plugin_geometric)
