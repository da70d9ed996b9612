# The campaign benchmark's workload (bench/campaign_bench.cc,
# scripts/bench-campaign.sh): 40 cells of the default demo (200 steps,
# greedy, 2-local and lagrangian), one seed each.
name: bench-40
base: demo
grid:
  seed: {from: 1, count: 40}
