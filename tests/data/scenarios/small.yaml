# A small valid demo scenario (tests/simulation/demo_scenario_test.cc).
name: fixture-small
seed: 42
region: {min: [0, 0], max: [40, 30]}
cameras:
  - {position: [0, 0], heading_deg: 45, fov_deg: 90}
  - {position: [40, 0], heading_deg: 135, fov_deg: 90}
targets:
  - {position: [20, 15]}
