"""A metric written in Python, registered by name, gives the builder the
same candidates as the built-in it mirrors; it is called once per target
with every pair at once."""

import numpy as np
import pytest

import foa


def range_gdop(positions, kinds, sigmas, mean, covariance, a, b):
    """The built-in range-gdop, 1 / sin(angle a-k-b), over all pairs at once
    (plugins/metrics/range_gdop_metric.cc, SineOfAngle)."""
    to_a = positions[a] - mean
    to_b = positions[b] - mean
    cross = np.abs(to_a[:, 0] * to_b[:, 1] - to_a[:, 1] * to_b[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        sine = cross / (np.linalg.norm(to_a, axis=1) * np.linalg.norm(to_b, axis=1))
        sine = np.where(np.isfinite(sine), np.minimum(sine, 1.0), 0.0)
        error = np.where(sine > 0, 1.0 / sine, np.inf)
    both_range = (kinds[a] == foa.RANGE) & (kinds[b] == foa.RANGE)
    return np.where(both_range, error, np.inf)


CALLS = []


def counted(*arguments):
    CALLS.append(len(arguments[5]))
    return range_gdop(*arguments)


foa.register_metric("py-range-gdop", counted, description="range-gdop in numpy")
foa.register_metric("py-range-gdop-per-pair", range_gdop, vectorized=False)


def scene_with_targets(seed):
    rng = np.random.default_rng(seed)
    sensors = [{"kind": "range" if i % 4 else "bearing", "position": list(p),
                "max_range": 6.0} for i, p in enumerate(rng.uniform(0, 10, (24, 2)))]
    occluders = [{"disc": {"center": [5, 5], "radius": 1.0}}]
    targets = [foa.TargetBelief(p) for p in rng.uniform(0, 10, (8, 2))]
    return foa.Scene(sensors=sensors, occluders=occluders), targets


@pytest.mark.parametrize("metric", ["py-range-gdop", "py-range-gdop-per-pair"])
def test_python_metric_gives_the_builtins_candidates(metric):
    scene, targets = scene_with_targets(seed=11)
    for assigner in ("greedy", "2-local", "exact"):
        builtin = foa.solve(foa.SceneInstance(scene, targets, "range-gdop", threshold=20),
                            assigner)
        python = foa.solve(foa.SceneInstance(scene, targets, metric, threshold=20), assigner)
        assert python.num_candidates == builtin.num_candidates > 20
        np.testing.assert_array_equal(python.tracks[["sensor_a", "sensor_b", "target"]],
                                      builtin.tracks[["sensor_a", "sensor_b", "target"]])
        np.testing.assert_allclose(python.tracks["error"], builtin.tracks["error"], rtol=1e-12)
        assert python.num_tracks == builtin.num_tracks


def test_vectorized_metric_is_called_once_per_target_seen():
    scene, targets = scene_with_targets(seed=11)
    CALLS.clear()
    answer = foa.solve(foa.SceneInstance(scene, targets, "py-range-gdop"), "greedy")
    # One call per target that two or more sensors see, all its pairs at once.
    assert 0 < len(CALLS) <= len(targets)
    assert sum(CALLS) >= answer.num_candidates
    assert any(name["name"] == "py-range-gdop" and name["description"] == "range-gdop in numpy"
               for name in foa.metrics())


def test_bad_metrics_raise():
    foa.register_metric("py-nan", lambda *arguments: np.full(len(arguments[5]), np.nan))
    foa.register_metric("py-short", lambda *arguments: np.zeros(1))
    scene, targets = scene_with_targets(seed=11)
    with pytest.raises(ValueError, match=r"^foa.register_metric: py-nan: returned nan for "
                                         r"sensors \d+ and \d+; an error is >= 0 or \+inf"):
        foa.solve(foa.SceneInstance(scene, targets, "py-nan"), "greedy")
    with pytest.raises(ValueError, match="py-short: must return one error per pair"):
        foa.solve(foa.SceneInstance(scene, targets, "py-short"), "greedy")
    with pytest.raises(ValueError, match="metric 'py-nan' is registered already"):
        foa.register_metric("py-nan", range_gdop)

    def broken(*arguments):
        raise KeyError("from the metric")

    foa.register_metric("py-broken", broken)
    with pytest.raises(KeyError, match="from the metric"):
        foa.solve(foa.SceneInstance(scene, targets, "py-broken"), "greedy")
