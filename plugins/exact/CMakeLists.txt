foa_add_plugin(exact exact_assigner.cc)
target_link_libraries(foa_plugin_exact PRIVATE PkgConfig::CBC)
