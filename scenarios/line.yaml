# Cameras on a line: the experiment of paper section 3.2.3 (Fig. 5), run by
# `foa experiment line` (docs/experiments.md). These are the built-in
# defaults; `foa experiment line --scenario FILE` reads a file like this one,
# in which every key is optional (a missing key keeps the value below) and
# an unknown key is an error. Units: metres, degrees, one step per time unit.
steps: 10000          # time steps, 1 to 1000000
seed: 1               # truth, starts and noise, 0 to 2^64 - 1; same seed, same numbers
cameras:
  # Bearing cameras on the line y = 0, looking along +y (180 degree field of
  # view), equally spaced: 10 m apart, a 90 m span.
  x: [0, 10, 20, 30, 40, 50, 60, 70, 80, 90]
  sigma_deg: 1.0      # bearing noise, standard deviation (the paper's 1 degree)
targets:
  count: 5            # at most half the cameras
  # The box the targets random-walk in (mirrored at its edges): as wide as
  # the cameras' span and as deep, 10 m clear of the cameras' line.
  region: {min: [0, 10], max: [90, 100]}
  step_sigma: 1.0     # each step's displacement per axis, m
  # start: [[10, 20], [30, 40], ...]   # optional; default: uniform in the box
# The assigner of the `greedy` strategy: line-greedy (paper 3.2.1: the
# farthest target takes the longest free baseline) or greedy (Table 3: the
# least Z / b first).
greedy: line-greedy
