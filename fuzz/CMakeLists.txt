# fuzz/ — libFuzzer harnesses of every input format foa reads
# (docs/reliability.md#fuzzing). Each harness is built
#  * with FOA_BUILD_FUZZERS (clang only, scripts/fuzz.sh) as <name>_fuzzer,
#    a libFuzzer program that searches for inputs that break its parser;
#  * with the test suite, by any compiler, as <name>_replay, which the
#    CTest test fuzz_regression_<name> runs on fuzz/regression/<name>/
#    (every input that ever failed) and on the harness's seeds.
# The seeds of a harness are listed in bin/fuzz/<name>.seeds for fuzz.sh.

# foa_add_fuzz_harness(NAME name LIBS lib... SEEDS glob...): globs relative
# to the source tree.
function(foa_add_fuzz_harness)
  cmake_parse_arguments(ARG "" "NAME" "LIBS;SEEDS" ${ARGN})
  set(seeds)
  foreach(pattern IN LISTS ARG_SEEDS)
    file(GLOB matches CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${pattern})
    list(APPEND seeds ${matches})
  endforeach()
  list(JOIN seeds "\n" seed_lines)
  file(WRITE ${PROJECT_BINARY_DIR}/bin/fuzz/${ARG_NAME}.seeds "${seed_lines}\n")
  set(regression ${CMAKE_CURRENT_SOURCE_DIR}/regression/${ARG_NAME})
  if(EXISTS ${regression})
    list(APPEND seeds ${regression})
  endif()

  if(FOA_BUILD_FUZZERS)
    add_executable(${ARG_NAME}_fuzzer ${ARG_NAME}_fuzzer.cc)
    target_link_libraries(${ARG_NAME}_fuzzer PRIVATE ${ARG_LIBS})
    target_link_options(${ARG_NAME}_fuzzer PRIVATE -fsanitize=fuzzer)
    set_target_properties(${ARG_NAME}_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                          ${PROJECT_BINARY_DIR}/bin/fuzz)
    foa_set_warnings(${ARG_NAME}_fuzzer)
  endif()
  if(FOA_BUILD_TESTS)
    add_executable(${ARG_NAME}_replay ${ARG_NAME}_fuzzer.cc replay_main.cc)
    target_link_libraries(${ARG_NAME}_replay PRIVATE ${ARG_LIBS})
    set_target_properties(${ARG_NAME}_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                          ${PROJECT_BINARY_DIR}/tests)
    foa_set_warnings(${ARG_NAME}_replay)
    add_test(NAME fuzz_regression_${ARG_NAME} COMMAND ${ARG_NAME}_replay ${seeds})
  endif()
endfunction()

foa_add_fuzz_harness(NAME instance_json LIBS foa::io foa::plugins
  SEEDS scenarios/*.json tests/data/*.json)
foa_add_fuzz_harness(NAME assignment_json LIBS foa::io foa::plugins
  SEEDS fuzz/seeds/assignment_json/*.json)
foa_add_fuzz_harness(NAME demo_scenario LIBS foa::simulation_scenarios
  SEEDS scenarios/demo*.yaml tests/data/scenarios/*.yaml)
foa_add_fuzz_harness(NAME experiment_scenario LIBS foa::simulation_scenarios
  SEEDS scenarios/line.yaml scenarios/circle.yaml)
foa_add_fuzz_harness(NAME campaign_file LIBS foa::simulation_scenarios
  SEEDS scenarios/campaign*.yaml bench/campaign*.yaml)
