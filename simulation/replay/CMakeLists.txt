# The replay: what a run records step by step for the browser (the recorder
# and its format, docs/replay.md).
foa_add_simulation_library(replay src/replay_recorder.cc)
target_link_libraries(foa_simulation_replay
  PUBLIC foa_simulation_scene_drawing foa_simulation_world foa::core
  PRIVATE nlohmann_json::nlohmann_json)
