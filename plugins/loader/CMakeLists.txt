# foa_plugin_loader: LoadPlugin(), the runtime plugin loader (dlopen). It
# lives here, not in foa::core, so that the core never loads code.
foa_add_plugin(loader plugin_loader.cc)
target_link_libraries(foa_plugin_loader PRIVATE ${CMAKE_DL_LIBS})
