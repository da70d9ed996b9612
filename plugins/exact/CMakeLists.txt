# exact: the optimum by CBC branch and bound, warm-started by greedy and 2-local.
foa_add_plugin(NAME exact
  SOURCES exact_assigner.cc
  DEPENDS foa_plugin_greedy foa_plugin_two_local
  PRIVATE_DEPENDS PkgConfig::FOA_CBC
  TESTS exact_assigner_test.cc)
