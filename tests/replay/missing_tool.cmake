# cmake -DTOOL=<name> -P missing_tool.cmake: the replay tests' stand-in
# when CMake found no TOOL (Node): it fails, naming the install script,
# rather than letting the tests pass unrun.
message(FATAL_ERROR "${TOOL} is missing for the replay tests: install it with "
                    "scripts/install-deps.sh, then configure again")
