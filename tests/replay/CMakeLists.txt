# The replay's tests in JavaScript (docs/replay.md): the page's decoder
# under Node's test runner, and the page itself in headless Chromium driven
# through the DevTools protocol (browser.js; no npm package). The fixture
# writes the runs they read: a short seeded demo, a short line experiment
# and a demo of 4,000 cameras. Without Node or Chromium the tests fail with
# a message naming scripts/install-deps.sh; they never pass unrun.
find_program(FOA_NODE NAMES node nodejs)
find_program(FOA_CHROMIUM NAMES chromium chromium-browser)

set(FOA_REPLAY_RUNS ${CMAKE_CURRENT_BINARY_DIR}/runs)
set(FOA_REPLAY_PARTICLES 30)
add_test(NAME replay_fixture_demo
         COMMAND foa_cli demo --steps 12 --seed 3 --threads 2
                 --replay-particles ${FOA_REPLAY_PARTICLES} --out ${FOA_REPLAY_RUNS}/demo)
add_test(NAME replay_fixture_line
         COMMAND foa_cli experiment line --steps 40 --out ${FOA_REPLAY_RUNS}/line)
add_test(NAME replay_fixture_many
         COMMAND foa_cli demo --scenario ${PROJECT_SOURCE_DIR}/tests/data/scenarios/replay_many_cameras.yaml
                 --out ${FOA_REPLAY_RUNS}/many)
set_tests_properties(replay_fixture_demo replay_fixture_line replay_fixture_many
                     PROPERTIES FIXTURES_SETUP replay_runs)

set(FOA_REPLAY_ENVIRONMENT
    FOA_REPLAY_DEMO_DIR=${FOA_REPLAY_RUNS}/demo
    FOA_REPLAY_LINE_DIR=${FOA_REPLAY_RUNS}/line
    FOA_REPLAY_MANY_DIR=${FOA_REPLAY_RUNS}/many
    FOA_REPLAY_PARTICLES=${FOA_REPLAY_PARTICLES}
    FOA_CHROMIUM=${FOA_CHROMIUM})
foreach(test replay_data replay_page)
  if(FOA_NODE)
    add_test(NAME ${test}_test
             COMMAND ${FOA_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/${test}.test.js)
  else()
    add_test(NAME ${test}_test
             COMMAND ${CMAKE_COMMAND} -DTOOL=Node -P ${CMAKE_CURRENT_SOURCE_DIR}/missing_tool.cmake)
  endif()
  set_tests_properties(${test}_test PROPERTIES FIXTURES_REQUIRED replay_runs
                       ENVIRONMENT "${FOA_REPLAY_ENVIRONMENT}" TIMEOUT 120)
endforeach()
