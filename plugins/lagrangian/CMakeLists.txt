foa_add_plugin(NAME lagrangian
  SOURCES lagrangian_assigner.cc ejection_chains.cc error_descent.cc lp_prices.cc
  DEPENDS foa_plugin_greedy foa_plugin_two_local
  PRIVATE_DEPENDS PkgConfig::FOA_CBC
  TESTS lagrangian_assigner_test.cc lp_prices_test.cc
  TEST_LIBS foa_plugin_exact)
