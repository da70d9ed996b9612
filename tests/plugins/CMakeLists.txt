# The tests of the plugins as a whole (each plugin's own tests are declared
# in its folder, plugins/<name>/tests/), and the helpers those share:
# geometric_instances.h (scenes and oracles of the geometric assigners) and
# metric_test_utils.h.
foa_add_test(NAME assigner_conformance_test SOURCES assigner_conformance_test.cc
             LIBS foa::plugins)

# Runtime plugins built with the tests only: for the loader's failure cases
# one built against another plugin ABI version and one whose entry point is
# misspelt; one of metrics alone and one of assigners alone.
# foa_use_test_plugins(target) hands their paths, and the example plugin's,
# to a test as FOA_EXAMPLE_PLUGIN, FOA_WRONG_VERSION_PLUGIN,
# FOA_MISSPELT_ENTRY_POINT_PLUGIN, FOA_METRIC_ONLY_PLUGIN and
# FOA_ASSIGNER_ONLY_PLUGIN.
# (A global property, as the function is called from tests/apps too.)
set_property(GLOBAL PROPERTY FOA_TEST_PLUGINS
             wrong_version misspelt_entry_point metric_only assigner_only)
get_property(test_plugins GLOBAL PROPERTY FOA_TEST_PLUGINS)
foreach(plugin IN LISTS test_plugins)
  add_library(foa_test_${plugin}_plugin MODULE ${plugin}_plugin.cc)
  target_link_libraries(foa_test_${plugin}_plugin PRIVATE foa::core)
  set_target_properties(foa_test_${plugin}_plugin PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  foa_set_warnings(foa_test_${plugin}_plugin)
endforeach()
function(foa_use_test_plugins target)
  target_compile_definitions(${target} PRIVATE
    FOA_EXAMPLE_PLUGIN="$<TARGET_FILE:foa_example_plugin>")
  add_dependencies(${target} foa_example_plugin)
  get_property(test_plugins GLOBAL PROPERTY FOA_TEST_PLUGINS)
  foreach(plugin IN LISTS test_plugins)
    string(TOUPPER ${plugin} macro)
    target_compile_definitions(${target} PRIVATE
      FOA_${macro}_PLUGIN="$<TARGET_FILE:foa_test_${plugin}_plugin>")
    add_dependencies(${target} foa_test_${plugin}_plugin)
  endforeach()
endfunction()

foa_add_test(NAME plugin_loader_test SOURCES plugin_loader_test.cc
             LIBS foa_plugin_loader foa::plugins)
foa_use_test_plugins(plugin_loader_test)
foa_add_test(NAME link_time_plugin_test SOURCES link_time_plugin_test.cc
             LIBS foa::plugins foa::io nlohmann_json::nlohmann_json)

foa_add_test(NAME switch_cost_test SOURCES switch_cost_test.cc LIBS foa::plugins)
foa_add_test(NAME attention_planner_test SOURCES attention_planner_test.cc LIBS foa::plugins)
