# exact: the optimum by CBC branch and bound, warm-started by the Lagrangian
# assigner, whose prices fix most candidates out of its programs.
foa_add_plugin(NAME exact
  SOURCES exact_assigner.cc
  DEPENDS foa_plugin_greedy foa_plugin_lagrangian
  PRIVATE_DEPENDS PkgConfig::FOA_CBC
  TESTS exact_assigner_test.cc)
