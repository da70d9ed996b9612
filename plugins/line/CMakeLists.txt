# Cameras on a line (paper 3.2): the line fit and the Table 1 / Lemma 4
# arithmetic every line assigner shares, and line-2approx itself.
foa_add_plugin(line
  ascending_order.cc
  camera_line.cc
  line_assignment.cc
  line_two_approx_assigner.cc
)
target_link_libraries(foa_plugin_line PUBLIC foa_plugin_geometric)
