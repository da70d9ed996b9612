# libfoa_example_plugin.so (in <build>/lib/): the example runtime plugin,
# loaded with `foa ... --plugin` (docs/plugins.md). A MODULE library is
# opened with dlopen, never linked against. It carries a static copy of
# foa::core and exports only its entry point: hidden visibility for its own
# code, --exclude-libs for the archives it links.
add_library(foa_example_plugin MODULE
  example_plugin.cc
  first_fit_assigner.cc
  long_range_penalty_metric.cc
)
target_include_directories(foa_example_plugin PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(foa_example_plugin PRIVATE foa::core)
set_target_properties(foa_example_plugin PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(foa_example_plugin PRIVATE LINKER:--exclude-libs,ALL)
foa_set_warnings(foa_example_plugin)
