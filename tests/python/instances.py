"""A seeded instance of the foundation's family in numpy: 2n sensors and n
targets in the unit square, each target's candidates all pairs of its K
nearest sensors, error r_a r_b / |sin angle| (as
foa/testing/random_instances.h's NearestSensorCandidates, not the same
draws)."""

import itertools

import numpy as np


def nearest_sensor_arrays(num_targets, nearest=20, seed=1):
    rng = np.random.default_rng(seed)
    sensors = rng.uniform(0, 1, (2 * num_targets, 2))
    targets = rng.uniform(0, 1, (num_targets, 2))
    distance = np.linalg.norm(targets[:, None, :] - sensors[None, :, :], axis=2)
    closest = np.sort(np.argsort(distance, axis=1)[:, :nearest], axis=1)
    first, second = (np.array(side) for side in zip(*itertools.combinations(range(nearest), 2)))
    a = closest[:, first]
    b = closest[:, second]
    to_a = sensors[a] - targets[:, None, :]
    to_b = sensors[b] - targets[:, None, :]
    cross = np.abs(to_a[..., 0] * to_b[..., 1] - to_a[..., 1] * to_b[..., 0])
    r_a = np.linalg.norm(to_a, axis=2)
    r_b = np.linalg.norm(to_b, axis=2)
    sine = cross / (r_a * r_b)
    error = np.minimum(r_a * r_b / np.maximum(sine, 1e-300), 1e300)
    target = np.repeat(np.arange(num_targets), len(first))
    return (a.ravel().astype(np.int32), b.ravel().astype(np.int32), target.astype(np.int32),
            error.ravel())
