# Runs the real `foa` binary on the fixtures in tests/data/. The binary's
# path reaches the test through FOA_BINARY; foa::plugins supplies the
# registered names the listings must show.
if(TARGET foa_cli)
  foa_add_test(NAME foa_solve_test SOURCES foa_solve_test.cc
               LIBS foa::plugins nlohmann_json::nlohmann_json)
  target_compile_definitions(foa_solve_test PRIVATE FOA_BINARY="$<TARGET_FILE:foa_cli>")
  add_dependencies(foa_solve_test foa_cli)
endif()
