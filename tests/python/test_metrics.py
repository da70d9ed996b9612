"""A metric written in Python, registered by name, gives the builder the
same candidates as the built-in it mirrors, batched or one pair at a time,
for one and two threads; batched, it is called once per chunk of targets
with every pair of the chunk at once."""

import numpy as np
import pytest

import foa


def range_gdop(positions, kinds, sigmas, target, means, covariances, a, b):
    """The built-in range-gdop, 1 / sin(angle a-k-b), over all pairs at once
    (plugins/metrics/range_gdop_metric.cc, SineOfAngle)."""
    mean = means[target[a]]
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
    CALLS.append(len(arguments[4]))  # the targets of the call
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


@pytest.mark.parametrize("num_threads", [1, 2])
@pytest.mark.parametrize("metric", ["py-range-gdop", "py-range-gdop-per-pair"])
def test_python_metric_gives_the_builtins_candidates(metric, num_threads):
    scene, targets = scene_with_targets(seed=11)
    for assigner in ("greedy", "2-local", "exact"):
        builtin = foa.solve(foa.SceneInstance(scene, targets, "range-gdop", threshold=20),
                            assigner)
        python = foa.solve(foa.SceneInstance(scene, targets, metric, threshold=20), assigner,
                           num_threads=num_threads)
        assert python.num_candidates == builtin.num_candidates > 20
        np.testing.assert_array_equal(python.tracks[["sensor_a", "sensor_b", "target"]],
                                      builtin.tracks[["sensor_a", "sensor_b", "target"]])
        np.testing.assert_allclose(python.tracks["error"], builtin.tracks["error"], rtol=1e-12)
        assert python.num_tracks == builtin.num_tracks


def seen_by_two(scene, targets):
    return sum(sum(scene.sees(s, t.mean) for s in range(len(scene.positions))) >= 2
               for t in targets)


def test_batched_metric_gives_the_per_pair_candidates_bitwise():
    """The batched call and one call per pair (the per-target path) rate
    every pair alike, whatever the thread count."""
    scene, targets = scene_with_targets(seed=5)
    answers = [foa.solve(foa.SceneInstance(scene, targets, metric, threshold=20), "greedy",
                         num_threads=num_threads)
               for metric in ("py-range-gdop", "py-range-gdop-per-pair")
               for num_threads in (1, 2)]
    assert answers[0].num_candidates > 20
    for answer in answers[1:]:
        np.testing.assert_array_equal(answer.tracks, answers[0].tracks)


def test_vectorized_metric_is_called_once_per_chunk():
    scene, targets = scene_with_targets(seed=11)
    CALLS.clear()
    answer = foa.solve(foa.SceneInstance(scene, targets, "py-range-gdop"), "greedy")
    # One thread: one call, every target that two or more sensors see.
    assert CALLS == [seen_by_two(scene, targets)]
    assert answer.num_candidates > 0
    CALLS.clear()
    foa.solve(foa.SceneInstance(scene, targets, "py-range-gdop"), "greedy", num_threads=2)
    # Two threads: four chunks a thread at most, each target in one.
    assert 1 <= len(CALLS) <= 8 and sum(CALLS) == seen_by_two(scene, targets)
    assert any(name["name"] == "py-range-gdop" and name["description"] == "range-gdop in numpy"
               for name in foa.metrics())


def test_bad_metrics_raise():
    foa.register_metric("py-nan", lambda *arguments: np.full(len(arguments[6]), np.nan))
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
