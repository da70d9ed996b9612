# The same claims on the dense scenario (200 cameras, 100 targets): more
# cameras and targets in the same region, so far more candidates per target.
#   build/bin/foa campaign scenarios/campaign-gain-dense.yaml --threads 2
name: gain-vs-density-dense
base: demo
scenario: demo-dense.yaml
strategies: [greedy, 2-local]
grid:
  threshold: [0.1, 0.3, 1, 3]
  steps: [100]
  seed: {from: 1, count: 20}
