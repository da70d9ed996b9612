# The paper's two demo claims (3.5.1), settled over placements and seeds:
# 2-local's gain over greedy in valid tracks per step, and how the gain
# varies with the density of the solution sets (delta_0: a larger threshold
# admits more candidate tracks per target). Each seed draws its own cameras,
# targets, truth and noise; the two strategies of one seed share them, so
# their difference is paired. Results: docs/campaigns.md.
#   build/bin/foa campaign scenarios/campaign-gain.yaml --threads 2
name: gain-vs-density
base: demo
strategies: [greedy, 2-local]
grid:
  threshold: [0.1, 0.3, 1, 3]
  seed: {from: 1, count: 200}
