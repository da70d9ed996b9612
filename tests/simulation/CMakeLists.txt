# Tests of foa::simulation, one executable per unit; a test of a private
# header (src/internal/) adds its folder's src/.
set(FOA_SIMULATION_DIR ${PROJECT_SOURCE_DIR}/simulation)
foa_add_test(NAME world_test SOURCES world_test.cc
             LIBS foa::simulation_world foa::simulation_scenarios)
target_link_libraries(world_test PRIVATE yaml-cpp)
target_include_directories(world_test PRIVATE ${FOA_SIMULATION_DIR}/scenarios/src)
# The chart kit alone: it links neither the world nor the scenes.
foa_add_test(NAME charts_test SOURCES charts_test.cc
             LIBS foa::simulation_charts foa::core PkgConfig::FOA_CAIRO)
target_include_directories(charts_test PRIVATE ${FOA_SIMULATION_DIR}/charts/src)
foa_add_test(NAME scene_snapshot_test SOURCES scene_snapshot_test.cc
             LIBS foa::simulation_scene_drawing PkgConfig::FOA_CAIRO)
foa_add_test(NAME demo_scenario_test SOURCES demo_scenario_test.cc LIBS foa::simulation_demo)
target_compile_definitions(demo_scenario_test PRIVATE
  FOA_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
foa_add_test(NAME demo_test SOURCES demo_test.cc
             LIBS foa::simulation_demo nlohmann_json::nlohmann_json)
foa_add_test(NAME experiment_test SOURCES experiment_test.cc
             LIBS foa::simulation_experiments nlohmann_json::nlohmann_json)
foa_add_test(NAME scene_view_test SOURCES scene_view_test.cc LIBS foa::simulation_scene_drawing)
foa_add_test(NAME replay_test SOURCES replay_test.cc
             LIBS foa::simulation_replay nlohmann_json::nlohmann_json)
foa_add_test(NAME campaign_file_test SOURCES campaign_file_test.cc
             LIBS foa::simulation_scenarios)
target_compile_definitions(campaign_file_test PRIVATE
  FOA_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
foa_add_test(NAME campaign_statistics_test SOURCES campaign_statistics_test.cc
             LIBS foa::simulation_campaigns)
foa_add_test(NAME campaign_test SOURCES campaign_test.cc
             LIBS foa::simulation_campaigns nlohmann_json::nlohmann_json)
# The campaigns as a build without MPI has them (FOA_HAVE_MPI 0), whatever
# this build found: what a process that mpirun started then does.
get_target_property(campaign_sources foa_simulation_campaigns SOURCES)
list(TRANSFORM campaign_sources PREPEND ${FOA_SIMULATION_DIR}/campaigns/)
foa_add_test(NAME campaign_without_mpi_test SOURCES campaign_without_mpi_test.cc
             ${campaign_sources}
             LIBS foa::simulation_scenarios foa::simulation_demo foa::simulation_experiments
                  foa::simulation_charts Boost::headers nlohmann_json::nlohmann_json)
target_compile_definitions(campaign_without_mpi_test PRIVATE FOA_HAVE_MPI=0)
target_include_directories(campaign_without_mpi_test PRIVATE
  ${FOA_SIMULATION_DIR}/campaigns/include ${FOA_SIMULATION_DIR}/campaigns/src)
