# Campaigns (`foa campaign`, campaign.h): the cells of a campaign file run in
# threads and across MPI ranks, their statistics and their outputs. MPI is
# optional: without it (FOA_WITH_MPI off, or no MPI found) a campaign runs in
# one process.
foa_add_simulation_library(campaigns
  src/campaign_run.cc
  src/campaign_report.cc
  src/campaign_statistics.cc
  src/mpi_world.cc)
target_link_libraries(foa_simulation_campaigns
  PUBLIC foa_simulation_scenarios foa_simulation_demo foa_simulation_experiments
         foa_simulation_charts foa_simulation_world
  PRIVATE $<BUILD_INTERFACE:Boost::headers> nlohmann_json::nlohmann_json)
if(FOA_MPI)
  target_link_libraries(foa_simulation_campaigns PRIVATE MPI::MPI_CXX)
  target_compile_definitions(foa_simulation_campaigns PRIVATE FOA_HAVE_MPI=1)
else()
  target_compile_definitions(foa_simulation_campaigns PRIVATE FOA_HAVE_MPI=0)
endif()
