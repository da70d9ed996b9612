# foa::core — the model (sensors, occluders, scene, beliefs), candidate
# tracks, the ErrorMetric and Assigner interfaces, registries, the valid-track
# builder, and the JSON instance format.
add_library(foa_core
  src/assigner.cc
  src/attention_planner.cc
  src/assignment_bound.cc
  src/candidate_components.cc
  src/candidate_set.cc
  src/error_metric.cc
  src/geometry.cc
  src/internal/visibility_index.cc
  src/input_error.cc
  src/logger.cc
  src/measurement_information.cc
  src/occluder.cc
  src/parallel.cc
  src/scene.cc
  src/sensor.cc
  src/target_belief.cc
  src/valid_track_builder.cc
)
add_library(foa::core ALIAS foa_core)
set_target_properties(foa_core PROPERTIES EXPORT_NAME core OUTPUT_NAME foa_core)
target_include_directories(foa_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(foa_core PUBLIC Eigen3::Eigen spdlog::spdlog Threads::Threads
                               PRIVATE TBB::tbb)
foa_set_warnings(foa_core)

# foa::io — the JSON instance and assignment formats (docs/formats.md) and
# atomic file output. nlohmann-json stays private to it.
add_library(foa_io
  src/io/assignment_json.cc
  src/io/commands.cc
  src/io/instance_json.cc
  src/io/json_reader.cc
  src/io/text_file.cc
)
add_library(foa::io ALIAS foa_io)
set_target_properties(foa_io PROPERTIES EXPORT_NAME io OUTPUT_NAME foa_io)
target_link_libraries(foa_io PUBLIC foa::core PRIVATE nlohmann_json::nlohmann_json)
foa_set_warnings(foa_io)
