"""python3 -m foa.bench: the Python module's two figures beside the C++ ones,
measured in the same run (docs/PERFORMANCE.md).

1. Greedy on 10^6 candidates from numpy: foa.Candidates(arrays) and
   foa.solve(..., "greedy") timed together, conversion and checks included,
   against what a C++ program pays for the same job on the same instance
   (foa_make_instance writes it: the nearest family, seed 1): the
   CandidateSet built from the tracks in memory, its checks included, then
   Assigner::Solve (`foa bench assign --no-bound`: build_seconds + seconds,
   each the least of three runs in one process).
   Neither side certifies the answer.
2. A vectorised Python metric over 10^5 candidates (expected-posterior's
   determinant in numpy, every target of the step in one call) against the
   built-in expected-posterior on the same scene, both timed inside the
   metric by the planner (PlanSummary.metric_seconds); `foa bench metric`
   on 10^5 candidates is printed for reference.

Each figure is the best of --repeats runs, on either side.

    PYTHONPATH=build/python python3 -m foa.bench [--bin build/bin]
"""

import argparse
import json
import os
import platform
import subprocess
import tempfile
import time

import numpy as np

import foa

TARGETS_FOR_A_MILLION = 5264  # x 190 candidates = 1,000,160


def processor():
    with open("/proc/cpuinfo") as cpuinfo:
        for line in cpuinfo:
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown"


def best_of(repeats, run):
    """The least wall time of `repeats` calls of run(), and its last result."""
    best, result = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        result = run()
        best = min(best, time.perf_counter() - start)
    return best, result


def greedy_figure(binaries, repeats):
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "million.json")
        with open(path, "w") as out:
            subprocess.run([os.path.join(binaries, "foa_make_instance"),
                            str(TARGETS_FOR_A_MILLION)], stdout=out, stderr=subprocess.DEVNULL,
                           check=True)
        tracks = foa.load_instance(path).tracks
    columns = [np.ascontiguousarray(tracks[name]) for name in
               ("sensor_a", "sensor_b", "target", "error")]

    # Greedy named `repeats` times runs that many times in one process, and
    # build_seconds is the least of three builds: warm, as the Python side's
    # best run is.
    cpp = json.loads(subprocess.run(
        [os.path.join(binaries, "foa"), "bench", "assign", "--targets",
         str(TARGETS_FOR_A_MILLION), "--assigners", ",".join(["greedy"] * repeats),
         "--no-bound"], capture_output=True, text=True, check=True).stdout)
    cpp_solve = min(row["seconds"] for row in cpp["assigners"])
    cpp_seconds = cpp["build_seconds"] + cpp_solve

    # The counts given, as a C++ program gives them to CandidateSet.
    counts = {"num_sensors": cpp["sensors"], "num_targets": cpp["targets"]}

    def solve():
        return foa.solve(foa.Candidates(*columns, **counts), "greedy", "min-error")

    python_seconds, answer = best_of(repeats, solve)
    assert cpp["candidates"] == len(columns[0])
    assert answer.num_tracks == cpp["assigners"][0]["tracks"]
    return {"candidates": len(columns[0]),
            "python_seconds": python_seconds,
            "python_solve_seconds": answer.seconds,
            "cpp_seconds": cpp_seconds,
            "cpp_build_seconds": cpp["build_seconds"],
            "cpp_solve_seconds": cpp_solve,
            "ratio": python_seconds / cpp_seconds}


def expected_posterior_determinant(positions, kinds, sigmas, target, means, covariances, a, b):
    """det((P0^-1 + I_a + I_b)^-1) = det(P0) / det(Id + P0 I_a + P0 I_b), each
    sensor's Fisher information at its target's mean
    (foa/measurement_information.h): a bearing sensor's is u' u'^T / (sigma r)^2,
    u' the unit vector across the line of sight; a range sensor's is
    u u^T / sigma^2, u along it. Per (sensor, target) row: N = P0 I plus half
    the identity, so that a pair's M = N_a + N_b is two gathers and a sum;
    numpy's per-call cost is paid per array, not per target or pair."""
    offset = means[target] - positions
    x, y = offset[:, 0], offset[:, 1]
    r2 = x * x + y * y
    bearing = kinds == foa.BEARING
    scale = 1.0 / (sigmas * sigmas * np.where(bearing, r2 * r2, r2))
    i00 = np.where(bearing, y * y, x * x) * scale
    i01 = np.where(bearing, -x * y, x * y) * scale
    i11 = np.where(bearing, x * x, y * y) * scale
    prior = covariances.reshape(-1, 4)[target]  # each row's target's P0
    c00, c01, c11 = prior[:, 0], prior[:, 1], prior[:, 3]
    n00 = 0.5 + c00 * i00 + c01 * i01
    n01 = c00 * i01 + c01 * i11
    n10 = c01 * i00 + c11 * i01
    n11 = 0.5 + c01 * i01 + c11 * i11

    def pair_sum(row_values):
        values = row_values.take(a)
        values += row_values.take(b)
        return values

    m00, m01, m10, m11 = pair_sum(n00), pair_sum(n01), pair_sum(n10), pair_sum(n11)
    m00 *= m11
    m01 *= m10
    m00 -= m01  # det M
    errors = (c00 * c11 - c01 * c01).take(a)
    errors /= m00
    return errors


def metric_scene(num_targets, rng):
    """Each target alone with 20 sensors around it (bearing and range
    alternately, 1 degree and 0.5 m): 190 pairs a target."""
    sensors, beliefs = [], []
    for k in range(num_targets):
        centre = np.array([100.0 * k, 0.0])
        for s in range(20):
            kind = "bearing" if s % 2 == 0 else "range"
            sensors.append({"kind": kind, "position": list(centre + rng.uniform(-10, 10, 2)),
                            "max_range": 30.0, "sigma": 0.017453292519943295 if s % 2 == 0
                            else 0.5})
        angle = np.pi * rng.uniform()
        rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
        root = rotation @ np.diag(rng.uniform(0.3, 1.0, 2))
        beliefs.append(foa.TargetBelief(centre + rng.uniform(-1, 1, 2), root @ root.T))
    return foa.Scene(sensors=sensors), beliefs


def metric_figure(binaries, repeats):
    if "numpy-expected-posterior" not in [info["name"] for info in foa.metrics()]:
        foa.register_metric("numpy-expected-posterior", expected_posterior_determinant)
    scene, beliefs = metric_scene(527, np.random.default_rng(1))  # 100,130 candidates
    figures, plans = {}, {}
    for name in ("expected-posterior", "numpy-expected-posterior"):
        planner = foa.AttentionPlanner(metric=name, assigner="greedy")
        best = float("inf")
        for _ in range(repeats):
            plan = planner.plan(scene, beliefs)
            best = min(best, plan.metric_seconds)
        figures[name] = (best, plan.num_candidates)
        plans[name] = plan
    # The numpy metric is the built-in's: greedy keeps the same tracks.
    np.testing.assert_allclose(plans["numpy-expected-posterior"].tracks["error"],
                               plans["expected-posterior"].tracks["error"], rtol=1e-9)
    cpp = json.loads(subprocess.run(
        [os.path.join(binaries, "foa"), "bench", "metric", "--candidates", "100000"],
        capture_output=True, text=True, check=True).stdout)
    cpp_seconds, candidates = figures["expected-posterior"]
    python_seconds, python_candidates = figures["numpy-expected-posterior"]
    assert candidates == python_candidates
    return {"candidates": candidates, "cpp_metric_seconds": cpp_seconds,
            "python_metric_seconds": python_seconds, "ratio": python_seconds / cpp_seconds,
            "cpp_bench_metric_seconds": cpp["seconds"]}


def main():
    default_bin = os.path.join(os.path.dirname(__file__), "..", "..", "bin")
    parser = argparse.ArgumentParser(prog="python3 -m foa.bench", description=__doc__)
    parser.add_argument("--bin", default=default_bin,
                        help="the folder of foa and foa_make_instance (default: the build's)")
    parser.add_argument("--repeats", type=int, default=3, help="best of this many runs")
    arguments = parser.parse_args()
    print(json.dumps({"processor": processor(),
                      "greedy_1e6": greedy_figure(arguments.bin, arguments.repeats),
                      "metric_1e5": metric_figure(arguments.bin, arguments.repeats)}, indent=2))


if __name__ == "__main__":
    main()
