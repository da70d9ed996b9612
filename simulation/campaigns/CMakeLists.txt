# Campaigns (`foa campaign`, campaign.h): the cells of a campaign file run in
# threads and across MPI ranks, their statistics and their outputs.
#
# MPI is optional (FOA_WITH_MPI, and MPI found: FOA_MPI). Its side is the
# module libfoa_campaign_mpi.so, which the library opens only in a process
# that mpirun started (src/internal/mpi_world.h says why), so nothing else
# links or loads MPI; without it a campaign runs in one process.
foa_add_simulation_library(campaigns
  src/campaign_run.cc
  src/campaign_report.cc
  src/campaign_statistics.cc
  src/mpi_world.cc)
target_link_libraries(foa_simulation_campaigns
  PUBLIC foa_simulation_scenarios foa_simulation_demo foa_simulation_experiments
         foa_simulation_charts foa_simulation_world
  PRIVATE $<BUILD_INTERFACE:Boost::headers> nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
if(FOA_MPI)
  add_library(foa_campaign_mpi MODULE src/mpi_module.cc)
  target_include_directories(foa_campaign_mpi PRIVATE src)
  target_link_libraries(foa_campaign_mpi PRIVATE MPI::MPI_CXX)
  foa_set_warnings(foa_campaign_mpi)
  add_dependencies(foa_simulation_campaigns foa_campaign_mpi)
  install(TARGETS foa_campaign_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  target_compile_definitions(foa_simulation_campaigns PRIVATE FOA_HAVE_MPI=1
    FOA_MPI_MODULE_BUILD_PATH="$<TARGET_FILE:foa_campaign_mpi>"
    FOA_MPI_MODULE_INSTALL_PATH="${CMAKE_INSTALL_FULL_LIBDIR}/$<TARGET_FILE_NAME:foa_campaign_mpi>")
else()
  target_compile_definitions(foa_simulation_campaigns PRIVATE FOA_HAVE_MPI=0)
endif()
