"""python3 -m foa.bench: the Python module's two figures beside the C++ ones,
measured in the same run (docs/PERFORMANCE.md).

1. Greedy on 10^6 candidates from numpy: foa.Candidates(arrays) and
   foa.solve(..., "greedy") timed together, conversion included, against
   the seconds `foa bench assign` reports for greedy on the same instance
   (foa_make_instance writes it: the nearest family, seed 1). `foa bench
   assign` certifies every answer, so the Python side solves with
   bound=True too; the same without the bound is printed beside it, against
   the C++ time inside Assigner::Solve.
2. A vectorised Python metric over 10^5 candidates (expected-posterior's
   determinant in numpy) against the built-in expected-posterior on the
   same scene, both timed inside the metric by the planner
   (PlanSummary.metric_seconds); `foa bench metric` on 10^5 candidates is
   printed for reference.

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
    cpp = json.loads(subprocess.run(
        [os.path.join(binaries, "foa"), "bench", "assign", "--targets",
         str(TARGETS_FOR_A_MILLION), "--assigners", "greedy"],
        capture_output=True, text=True, check=True).stdout)
    cpp_seconds = cpp["assigners"][0]["seconds"]

    def solve(bound):
        return foa.solve(foa.Candidates(*columns), "greedy", "min-error", bound=bound)

    bound_seconds, bounded = best_of(repeats, lambda: solve(True))
    plain_seconds, plain = best_of(repeats, lambda: solve(False))
    assert bounded.num_tracks == cpp["assigners"][0]["tracks"]
    return {"candidates": len(columns[0]),
            "cpp_bench_assign_seconds": cpp_seconds,
            "python_seconds": bound_seconds, "ratio": bound_seconds / cpp_seconds,
            "python_seconds_without_bound": plain_seconds,
            "cpp_solve_seconds_without_bound": plain.seconds,
            "ratio_without_bound": plain_seconds / plain.seconds}


def expected_posterior_determinant(positions, kinds, sigmas, mean, covariance, a, b):
    """det((P0^-1 + I_a + I_b)^-1) = det(P0) / det(Id + P0 (I_a + I_b)), each
    sensor's Fisher information at the mean (foa/measurement_information.h)."""
    offset = mean - positions
    r = np.linalg.norm(offset, axis=1)
    u = offset / r[:, None]
    bearing = kinds == foa.BEARING
    direction = np.where(bearing[:, None], np.stack([-u[:, 1], u[:, 0]], axis=1), u)
    scale = 1.0 / (sigmas**2 * np.where(bearing, r**2, 1.0))
    information = scale[:, None, None] * direction[:, :, None] * direction[:, None, :]
    pair = information[a] + information[b]
    m = np.eye(2) + covariance @ pair
    det_m = m[:, 0, 0] * m[:, 1, 1] - m[:, 0, 1] * m[:, 1, 0]
    return np.linalg.det(covariance) / det_m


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
    figures = {}
    for name in ("expected-posterior", "numpy-expected-posterior"):
        planner = foa.AttentionPlanner(metric=name, assigner="greedy")
        best = float("inf")
        for _ in range(repeats):
            plan = planner.plan(scene, beliefs)
            best = min(best, plan.metric_seconds)
        figures[name] = (best, plan.num_candidates)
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
