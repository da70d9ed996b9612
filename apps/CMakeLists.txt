# The `foa` command line (docs/cli.md). Argument wiring only: the commands
# themselves are library code in foa::io (foa/io/commands.h), with tests;
# --plugin goes through the loader of plugins/loader/.
add_executable(foa_cli foa/main.cc foa/bench_commands.cc)
set_target_properties(foa_cli PROPERTIES OUTPUT_NAME foa)
target_link_libraries(foa_cli PRIVATE foa::plugins foa_plugin_loader foa::io foa::filters
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
foa_set_warnings(foa_cli)
