# The replay: what a run records step by step for the browser (the recorder
# and its format, docs/replay.md) and the self-contained replay.html that
# plays it back. The page is plain HTML, CSS and JavaScript in page/,
# compiled into the library at build time by embed_page.cmake: no bundler,
# nothing downloaded.
set(FOA_REPLAY_PAGE_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/page/replay.html
  ${CMAKE_CURRENT_SOURCE_DIR}/page/replay.css
  ${CMAKE_CURRENT_SOURCE_DIR}/page/replay_data.js
  ${CMAKE_CURRENT_SOURCE_DIR}/page/replay.js)
set(FOA_REPLAY_PAGE_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/replay_page_sources.cc)
add_custom_command(
  OUTPUT ${FOA_REPLAY_PAGE_SOURCES}
  COMMAND ${CMAKE_COMMAND} -DPAGE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/page
          -DOUTPUT=${FOA_REPLAY_PAGE_SOURCES} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${FOA_REPLAY_PAGE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Embedding the replay page")

foa_add_simulation_library(replay src/replay_recorder.cc src/replay_page.cc
                           ${FOA_REPLAY_PAGE_SOURCES})
target_link_libraries(foa_simulation_replay
  PUBLIC foa_simulation_scene_drawing foa_simulation_world foa::core
  PRIVATE nlohmann_json::nlohmann_json)
