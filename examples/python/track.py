"""The demo's tracking loop in Python: 20 cameras on a plane track 10 targets.

Each step the particle filters predict, foa's planner picks a camera pair per
target (valid tracks under delta_0, greedy's warm start, 2-local), the
pairs measure their bearings where truth lets them see, and the filters
fuse them. The scene is that of scenarios/demo.yaml; the picture shows it
with the tasked pairs at four steps, and below, as the paper's Fig. 14,
the valid tracks of every step: 2-local's and those of its greedy start.

    PYTHONPATH=build/python python3 examples/python/track.py --out track.png
"""

import argparse
import math

import numpy as np

import foa
from foa import filters

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--steps", type=int, default=40)
parser.add_argument("--seed", type=int, default=1)
parser.add_argument("--out", default="track.png", help="the picture (PNG)")
arguments = parser.parse_args()
rng = np.random.default_rng(arguments.seed)

# scenarios/demo.yaml: a jittered 5 x 4 grid of cameras with random headings,
# half-plane views 60 m deep, a pillar and a kiosk in a 100 m square.
grid = [(10 + 20 * i, 12.5 + 25 * j) for i in range(5) for j in range(4)]
cameras = [{"kind": "bearing", "position": list(np.add(p, rng.uniform(-4, 4, 2))),
            "heading": float(rng.uniform(-math.pi, math.pi)), "fov": math.pi,
            "max_range": 60.0, "sigma": math.radians(1)} for p in grid]
occluders = [{"disc": {"center": [50, 50], "radius": 6}},
             {"polygon": [[20, 70], [32, 70], [32, 78], [20, 78]]}]
scene = foa.Scene(sensors=cameras, occluders=occluders)

truth = rng.uniform(10, 90, (10, 2))
bank = filters.FilterBank(type="particle", num_particles=1000, process_noise=0.125,
                          seed=arguments.seed)
for position in truth:
    bank.add(foa.TargetBelief(position + rng.normal(0, 2, 2), 4 * np.eye(2)))
planner = foa.AttentionPlanner(metric="particle-expected", threshold=0.3, assigner="2-local")

history, shown, valid_tracks = [], {}, []
for step in range(1, arguments.steps + 1):
    truth = np.clip(truth + rng.normal(0, 0.5, truth.shape), 0, 100)
    bank.predict(1.0)
    plan = planner.plan(scene, bank)
    measurements = [[] for _ in range(len(bank))]
    for a, b, target, _ in plan.tracks:
        for camera in (a, b):
            if scene.sees(int(camera), truth[target]):  # occlusion in truth
                d = truth[target] - scene.positions[camera]
                bearing = math.atan2(d[1], d[0]) + rng.normal(0, math.radians(1))
                measurements[target].append(
                    filters.Measurement.from_sensor(scene, int(camera), bearing))
    bank.update(measurements)
    estimates = np.array([belief.mean for belief in bank.beliefs()])
    error = np.sqrt(np.mean(np.sum((estimates - truth) ** 2, axis=1)))
    history.append((truth.copy(), estimates))
    valid_tracks.append((plan.num_tracks, plan.warm_start_tracks))
    if step in (1, arguments.steps // 3, 2 * arguments.steps // 3, arguments.steps):
        shown[step] = (truth.copy(), estimates, plan.tracks.copy())
    print(f"step {step:3d}: {plan.num_tracks} of {len(bank)} tracked, "
          f"{plan.num_candidates} candidates, rms error {error:.2f} m")

# The picture: the scene, the paths, the pairs tasked at four steps; below,
# the valid tracks per step.
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon, Wedge  # noqa: E402

figure = plt.figure(figsize=(4 * len(shown), 6.4))
grid = figure.add_gridspec(2, len(shown), height_ratios=[4.2, 2.2])
axes = [figure.add_subplot(grid[0, column]) for column in range(len(shown))]
paths = np.array([truth_then for truth_then, _ in history])
for axis, (step, (truth_now, estimates, tracks)) in zip(axes, shown.items()):
    for camera in cameras:
        x, y = camera["position"]
        heading = math.degrees(camera["heading"])
        axis.add_patch(Wedge((x, y), 6, heading - 90, heading + 90, color="0.85"))
        axis.plot(x, y, "k^", markersize=4)
    axis.add_patch(Circle((50, 50), 6, color="0.4"))
    axis.add_patch(Polygon([[20, 70], [32, 70], [32, 78], [20, 78]], color="0.4"))
    axis.plot(paths[:step, :, 0], paths[:step, :, 1], color="tab:blue", linewidth=0.6)
    for a, b, target, _ in tracks:
        for camera in (a, b):
            axis.plot(*zip(scene.positions[camera], estimates[target]), color="tab:orange",
                      linewidth=0.8)
    axis.plot(truth_now[:, 0], truth_now[:, 1], "o", color="tab:blue", markersize=4)
    axis.plot(estimates[:, 0], estimates[:, 1], "x", color="tab:red", markersize=5)
    axis.set_title(f"step {step}: {len(tracks)} pairs tasked")
    axis.set_xlim(0, 100)
    axis.set_ylim(0, 100)
    axis.set_aspect("equal")
    axis.set_xticks([])
    axis.set_yticks([])
counts = figure.add_subplot(grid[1, :])
steps = np.arange(1, len(valid_tracks) + 1)
counts.plot(steps, [tracked for tracked, _ in valid_tracks], color="tab:orange",
            label="2-local")
counts.plot(steps, [start for _, start in valid_tracks], color="tab:blue", label="greedy start")
counts.set_xlabel("step")
counts.set_ylabel("valid tracks")
counts.set_ylim(0, len(bank) + 0.5)
counts.legend(loc="lower right")
figure.tight_layout()
figure.savefig(arguments.out, dpi=70)
print(f"picture: {arguments.out}")
