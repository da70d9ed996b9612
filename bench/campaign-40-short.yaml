# The short variant of bench/campaign-40.yaml: 40 cells of 100 steps,
# greedy and 2-local, about 0.1 s each, where MPI's start weighs most
# (docs/PERFORMANCE.md, "Campaigns").
name: bench-40-short
base: demo
strategies: [greedy, 2-local]
grid:
  steps: [100]
  seed: {from: 1, count: 40}
