# The campaign benchmark's workload (bench/campaign_bench.cc,
# scripts/bench-campaign.sh): 40 cells of the default demo, 100 steps,
# greedy against 2-local, one seed each.
name: bench-40
base: demo
strategies: [greedy, 2-local]
grid:
  steps: [100]
  seed: {from: 1, count: 40}
