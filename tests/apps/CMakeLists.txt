# Runs the real `foa` binary on the fixtures in tests/data/. The binary's
# path reaches the test through FOA_BINARY; foa::plugins supplies the
# registered names the listings must show. foa_plugin_test also gets the
# example plugin and the test plugins of tests/plugins/ (foa_use_test_plugins).
if(TARGET foa_cli)
  foa_add_test(NAME option_checks_test SOURCES option_checks_test.cc LIBS foa_cli_options)
  foa_add_test(NAME foa_solve_test SOURCES foa_solve_test.cc
               LIBS foa::plugins nlohmann_json::nlohmann_json)
  foa_add_test(NAME foa_plugin_test SOURCES foa_plugin_test.cc
               LIBS foa::core nlohmann_json::nlohmann_json)
  foa_use_test_plugins(foa_plugin_test)
  foa_add_test(NAME foa_bench_test SOURCES foa_bench_test.cc LIBS nlohmann_json::nlohmann_json)
  foa_add_test(NAME foa_demo_test SOURCES foa_demo_test.cc LIBS nlohmann_json::nlohmann_json)
  foa_use_test_plugins(foa_demo_test)
  foa_add_test(NAME foa_experiment_test SOURCES foa_experiment_test.cc
               LIBS nlohmann_json::nlohmann_json)
  # With MPI, mpirun (MPIEXEC_EXECUTABLE, FindMPI's) runs two ranks of foa.
  foa_add_test(NAME foa_campaign_test SOURCES foa_campaign_test.cc
               LIBS nlohmann_json::nlohmann_json)
  foa_use_test_plugins(foa_campaign_test)
  if(FOA_MPI)
    target_compile_definitions(foa_campaign_test PRIVATE FOA_HAVE_MPI=1
                               FOA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  else()
    target_compile_definitions(foa_campaign_test PRIVATE FOA_HAVE_MPI=0)
  endif()
  foreach(test foa_solve_test foa_plugin_test foa_bench_test foa_demo_test foa_experiment_test
               foa_campaign_test)
    target_compile_definitions(${test} PRIVATE FOA_BINARY="$<TARGET_FILE:foa_cli>")
    add_dependencies(${test} foa_cli)
  endforeach()

  # Mutated numbers of the shipped scenarios and instances through the real
  # binary (foa_mutation.cc); scripts/mutate.sh runs many more.
  add_executable(foa_mutation foa_mutation.cc)
  set_target_properties(foa_mutation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  foa_set_warnings(foa_mutation)
  add_dependencies(foa_mutation foa_cli)
  add_test(NAME foa_mutation
           COMMAND foa_mutation --foa $<TARGET_FILE:foa_cli> --root ${PROJECT_SOURCE_DIR}
                   --runs 240 --seed 1 --jobs 2 --time-limit 30)
endif()
