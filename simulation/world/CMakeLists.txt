# The simulated world: regions, ground-truth trajectories, common random
# numbers, and the output folder and progress of a run.
foa_add_simulation_library(world
  src/common_random_numbers.cc
  src/output_folder.cc
  src/progress.cc
  src/region.cc
  src/trajectory.cc)
target_link_libraries(foa_simulation_world PUBLIC foa::core foa::io)
