# The `foa` command line (docs/cli.md). Argument wiring only: the commands
# themselves are library code in foa::io (foa/io/commands.h) and
# foa::simulation (the demo and the experiments), with tests; --plugin goes
# through the loader of plugins/loader/.
#
# The option checks (CLI11 validators with foa's messages) are a small
# library of their own so that tests/apps can test them without the binary.
add_library(foa_cli_options STATIC foa/option_checks.cc foa/param_option.cc)
target_include_directories(foa_cli_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/foa)
target_link_libraries(foa_cli_options PUBLIC foa::io CLI11::CLI11)
foa_set_warnings(foa_cli_options)

add_executable(foa_cli foa/main.cc foa/bench_commands.cc foa/campaign_command.cc foa/demo_command.cc
               foa/experiment_command.cc foa/plugin_option.cc foa/progress_bar.cc)
set_target_properties(foa_cli PROPERTIES OUTPUT_NAME foa)
target_link_libraries(foa_cli PRIVATE foa_cli_options foa::plugins foa_plugin_loader foa_bench_runs
                      foa::io foa::filters
                      foa::simulation CLI11::CLI11 nlohmann_json::nlohmann_json glog::glog)
foa_set_warnings(foa_cli)
