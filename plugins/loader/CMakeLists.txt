# foa_plugin_loader: LoadPlugin(), the runtime plugin loader (dlopen). It
# lives here, not in foa::core, so that the core never loads code.
foa_add_plugin(NAME loader SOURCES plugin_loader.cc PRIVATE_DEPENDS ${CMAKE_DL_LIBS})
