# Range sensors on a circle: the experiment of paper section 3.3.1 (Fig. 12),
# run by `foa experiment circle` (docs/experiments.md). These are the
# built-in defaults; `foa experiment circle --scenario FILE` reads a file
# like this one, in which every key is optional (a missing key keeps the
# value below) and an unknown key is an error. Units: metres, seconds.
steps: 10000          # time steps, 1 to 1000000
seed: 1               # truth, starts and noise, 0 to 2^64 - 1; same seed, same numbers
dt: 1.0               # seconds per step
sensors:
  count: 16           # range sensors, a multiple of 4, equally spaced; sensor 0 at angle 0
  radius: 50          # the circle, about the origin, m
  sigma: 1.0          # range noise, standard deviation, m
robots:
  count: 8            # at most half the sensors
  region_radius: 45   # the robots stay in this disc about the centre, m
  # Constant velocity with white-noise acceleration, mirrored at the disc's
  # edge, speed clipped: pseudo-random trajectories.
  speed: 1.0          # initial speed, m/s, along a random heading
  acceleration_noise: 0.05   # m^2/s^3
  max_speed: 2.0      # m/s
  # start: [[0, 10], [20, -5], ...]   # optional; default: uniform in the disc
odometry_sigma: 0.2   # noise of each step's measured displacement, per axis, m
initial_sigma: 1.0    # the filters start at the truth plus this noise, with this spread, m
