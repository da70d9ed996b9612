# A campaign small enough for the mutation test (tests/apps/foa_mutation.cc):
# the built-in demo scenario, one strategy, two cells. Its numbers are grid
# values of keys whose size does not scale the work.
name: mutation-subject
base: demo
strategies: [greedy]
grid:
  threshold: [0.3, 1]
  motion.step_sigma: [0.5]
