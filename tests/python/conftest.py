"""Shared fixtures of the Python tests: the `foa` command line, the example
plugin and seeded instances, from the environment CTest sets
(tests/python/CMakeLists.txt)."""

import json
import os
import subprocess

import numpy as np
import pytest

FOA_CLI = os.environ.get("FOA_CLI", "foa")
EXAMPLE_PLUGIN = os.environ.get("FOA_EXAMPLE_PLUGIN", "")


def run_cli(*arguments):
    """`foa ARGUMENTS`: (exit status, stdout, stderr)."""
    done = subprocess.run([FOA_CLI, *arguments], capture_output=True, text=True, check=False)
    return done.returncode, done.stdout, done.stderr


def without_seconds(text):
    """Assignment JSON without its "seconds" line: the rest is deterministic."""
    return "\n".join(line for line in text.splitlines() if '"seconds"' not in line)


def random_arrays(seed, num_sensors=12, num_targets=6, per_target=10):
    """Seeded explicit candidates as four arrays: distinct pairs per target."""
    rng = np.random.default_rng(seed)
    rows = []
    for target in range(num_targets):
        pairs = set()
        while len(pairs) < per_target:
            a, b = sorted(rng.choice(num_sensors, size=2, replace=False))
            pairs.add((int(a), int(b)))
        for a, b in sorted(pairs):
            rows.append((a, b, target, float(rng.uniform(0.1, 5.0))))
    sensor_a, sensor_b, target, error = (np.array(column) for column in zip(*rows))
    return sensor_a, sensor_b, target, error


def write_explicit(path, arrays, num_sensors, num_targets):
    """The arrays as an explicit-form instance file."""
    sensor_a, sensor_b, target, error = arrays
    tracks = [[int(a), int(b), int(k), float(e)]
              for a, b, k, e in zip(sensor_a, sensor_b, target, error)]
    path.write_text(json.dumps({"num_sensors": num_sensors, "num_targets": num_targets,
                                "tracks": tracks}))


@pytest.fixture(scope="session")
def cli():
    return run_cli
