# The `foa` command line (docs/cli.md). Argument wiring only: the commands
# themselves are library code in foa::io (foa/io/commands.h), with tests.
add_executable(foa_cli foa/main.cc)
set_target_properties(foa_cli PROPERTIES OUTPUT_NAME foa)
target_link_libraries(foa_cli PRIVATE foa::plugins foa::io CLI11::CLI11)
foa_set_warnings(foa_cli)
