"""The filters and the planner loop from Python: the README's tracker (four
cameras on a line, two targets, lagrangian, an EKF per target) converges
as its C++ version does, and each filter fuses what it can."""

import math

import numpy as np
import pytest

import foa
from foa import filters


def test_readme_tracker_converges():
    scene = foa.Scene(sensors=[{"kind": "bearing", "position": [x, 0]} for x in (0, 30, 60, 90)])
    truth = np.array([[20.0, 40.0], [70.0, 30.0]])
    planner = foa.AttentionPlanner(assigner="lagrangian", objective="min-error")
    bank = filters.FilterBank(process_noise=0.1)
    for seen in truth:
        bank.add(foa.TargetBelief(seen + [3, -2], 25 * np.eye(2)))
    for _ in range(20):
        bank.predict(1.0)
        plan = planner.plan(scene, bank)
        assert plan.num_tracks == 2 and plan.status == "solved"
        measurements = [[] for _ in range(len(bank))]
        for track in plan.tracks:
            for camera in (track["sensor_a"], track["sensor_b"]):
                d = truth[track["target"]] - scene.positions[camera]
                measurements[track["target"]].append(
                    filters.Measurement.from_sensor(scene, int(camera), math.atan2(d[1], d[0])))
        reports = bank.update(measurements)
        assert [report["num_fused"] for report in reports] == [2, 2]
    worst = max(np.linalg.norm(b.mean - t) for b, t in zip(bank.beliefs(), truth))
    assert worst < 0.5


@pytest.mark.parametrize("kind", [filters.ExtendedKalmanFilter, filters.UnscentedKalmanFilter,
                                  filters.ParticleFilter])
def test_bearing_filters_shrink_their_covariance(kind):
    scene = foa.Scene(sensors=[{"kind": "bearing", "position": [0, 0]},
                               {"kind": "bearing", "position": [10, 0]}])
    prior = foa.TargetBelief([5.5, 4.5], 4 * np.eye(2))
    made = kind(prior, num_particles=2000, seed=4) if kind is filters.ParticleFilter \
        else kind(prior)
    truth = np.array([5.0, 5.0])
    for _ in range(5):
        made.predict(0.1)
        made.update([filters.Measurement.from_sensor(
            scene, i, math.atan2(*(truth - scene.positions[i])[::-1])) for i in (0, 1)])
    belief = made.belief
    assert np.linalg.norm(belief.mean - truth) < 0.3
    assert np.trace(belief.covariance) < 0.1 * np.trace(prior.covariance)
    if kind is filters.ParticleFilter:
        assert belief.particles.shape == (2000, 2)
        assert belief.weights.sum() == pytest.approx(1.0)


def test_kalman_filter_fuses_position_fixes_only():
    made = filters.KalmanFilter(foa.TargetBelief([0, 0], np.eye(2)), motion="constant-velocity")
    scene = foa.Scene(sensors=[{"kind": "bearing", "position": [0, 0]}])
    report = made.update([filters.Measurement.position_fix([1.0, 0.0], np.eye(2)),
                          filters.Measurement.from_sensor(scene, 0, 0.5)])
    assert (report["num_fused"], report["num_rejected"]) == (1, 1)
    # Two unit-variance estimates of x: the mean is halfway.
    assert made.position_mean == pytest.approx([0.5, 0.0])


def test_bad_filter_options_raise():
    with pytest.raises(ValueError, match="unknown motion 'walk'"):
        filters.FilterBank(motion="walk")
    with pytest.raises(ValueError, match="prior: needs a covariance"):
        filters.ParticleFilter(foa.TargetBelief([0, 0]))
    with pytest.raises(ValueError, match="^planner: "):
        foa.AttentionPlanner(assigner="nope")
