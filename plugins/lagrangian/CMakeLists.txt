foa_add_plugin(lagrangian lagrangian_assigner.cc ejection_chains.cc error_descent.cc lp_prices.cc)
target_link_libraries(foa_plugin_lagrangian PUBLIC foa_plugin_greedy foa_plugin_two_local
                      PRIVATE PkgConfig::FOA_CBC)
