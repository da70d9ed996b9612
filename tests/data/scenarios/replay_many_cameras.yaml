# A scene of 4,000 cameras for the replay page's level-of-detail test
# (tests/replay/replay_page.test.js): a 2 km square at the city's density
# of cameras, few targets and particles, so that the run takes a moment
# and the page has many cameras to draw. One target starts at the centre,
# where the test zooms in.
name: many-cameras
steps: 2
seed: 5
threshold: 0.3
metric: particle-expected
strategies: [greedy, 2-local]
region: {min: [0, 0], max: [2000, 2000]}
motion: {model: random-walk, step_sigma: 0.5}
filter: {particles: 40, initial_sigma: 2.0}
scatter_cameras: {count: 4000, fov_deg: 120, range: 80, sigma_deg: 1}
targets:
  - {position: [1000, 1000]}
scatter_targets: {count: 39}
