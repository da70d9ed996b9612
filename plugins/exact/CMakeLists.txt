foa_add_plugin(exact exact_assigner.cc)
target_link_libraries(foa_plugin_exact PUBLIC foa_plugin_greedy PRIVATE PkgConfig::FOA_CBC)
