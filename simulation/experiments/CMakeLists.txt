# The paper's line and circle experiments (3.2.3, 3.3.1, `foa experiment`):
# their strategies as pairing rules, their runs, and their outputs (the
# JSON, the CSV, the report, the histograms and the replay).
foa_add_simulation_library(experiments
  src/experiment.cc
  src/experiment_circle.cc
  src/experiment_line.cc
  src/experiment_rules.cc)
target_link_libraries(foa_simulation_experiments
  PUBLIC foa_simulation_scenarios foa_simulation_charts foa_simulation_replay foa_simulation_world
         foa::filters
         foa::plugins
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
