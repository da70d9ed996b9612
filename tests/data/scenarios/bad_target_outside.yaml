# The second target (line 9) lies outside the region
# (tests/simulation/demo_scenario_test.cc).
region: {min: [0, 0], max: [40, 30]}
cameras:
  - {position: [0, 0]}
  - {position: [40, 0]}
targets:
  - {position: [20, 15]}
  - {position: [41, 15]}
