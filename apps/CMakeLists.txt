# The `foa` command line (docs/cli.md). Argument wiring only: the commands
# themselves are library code in foa::io (foa/io/commands.h) and
# foa::simulation (the demo and the experiments), with tests; --plugin goes
# through the loader of plugins/loader/.
add_executable(foa_cli foa/main.cc foa/bench_commands.cc foa/demo_command.cc
               foa/experiment_command.cc foa/param_option.cc foa/plugin_option.cc
               foa/progress_bar.cc)
set_target_properties(foa_cli PROPERTIES OUTPUT_NAME foa)
target_link_libraries(foa_cli PRIVATE foa::plugins foa_plugin_loader foa_bench_runs
                      foa::io foa::filters
                      foa::simulation CLI11::CLI11 nlohmann_json::nlohmann_json glog::glog)
foa_set_warnings(foa_cli)
