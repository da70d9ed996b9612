"""Every registered assigner, on instances built from arrays or scenes in
Python, gives exactly the `foa solve` answer on the same instance written
as JSON: the same JSON, byte for byte, but for the measured seconds."""

import json
import math

import numpy as np
import pytest

import foa
from conftest import random_arrays, run_cli, without_seconds, write_explicit


def line_scene(num_cameras=8):
    """Equally spaced cameras on y = 0 and targets above them: the line
    assigners' geometry."""
    sensors = [{"kind": "bearing", "position": [2.0 * i, 0.0]} for i in range(num_cameras)]
    targets = [{"position": [1.0 + 3.1 * k, 4.0 + k]} for k in range(num_cameras // 2)]
    return sensors, targets


def circle_scene(num_targets=2):
    """4n range sensors equally spaced on the unit circle, targets inside."""
    count = 4 * num_targets
    sensors = [{"kind": "range", "position": [math.cos(2 * math.pi * i / count),
                                              math.sin(2 * math.pi * i / count)]}
               for i in range(count)]
    targets = [{"position": [0.3 * k - 0.2, 0.1 * k]} for k in range(num_targets)]
    return sensors, targets


def scene_instance(sensors, targets, metric):
    return foa.SceneInstance(foa.Scene(sensors=sensors),
                             [foa.TargetBelief(t["position"]) for t in targets], metric=metric)


SCENES = {"line": (line_scene, "stereo-z-over-b"), "circle": (circle_scene, "range-gdop")}


def scene_for(name):
    return "circle" if name.startswith("circle") else "line"


@pytest.mark.parametrize("info", foa.assigners(), ids=lambda info: info["name"])
def test_every_assigner_matches_foa_solve(info, tmp_path):
    name = info["name"]
    objectives = info["objectives"]
    for objective in objectives:
        path = tmp_path / "instance.json"
        if info["needs_scene"]:
            make, metric = SCENES[scene_for(name)]
            sensors, targets = make()
            instance = scene_instance(sensors, targets, metric)
            path.write_text(json.dumps({"sensors": sensors, "targets": targets,
                                        "metric": metric}))
        else:
            arrays = random_arrays(seed=7)
            instance = foa.Candidates(*arrays, num_sensors=12, num_targets=6)
            write_explicit(path, arrays, 12, 6)
        answer = foa.solve(instance, name, objective)
        assert answer.status == "solved", answer.message
        status, out, err = run_cli("solve", str(path), "--assigner", name,
                                   "--objective", objective)
        assert status == 0, err
        assert without_seconds(answer.to_json()) == without_seconds(out)
        assert answer.to_json().count("\n") == out.count("\n")
        parsed = json.loads(out)
        assert answer.num_tracks == parsed["num_tracks"] == len(answer.tracks)
        assert answer.total_error == parsed["total_error"]
        assert list(answer.untracked_targets) == parsed["untracked_targets"]
        assert [[int(t["sensor_a"]), int(t["sensor_b"])] for t in answer.tracks] == \
            [t["sensors"] for t in parsed["tracks"]]


def test_threshold_warm_start_and_parameters_match_foa_solve(tmp_path):
    arrays = random_arrays(seed=3)
    instance = foa.Candidates(*arrays, num_sensors=12, num_targets=6)
    path = tmp_path / "instance.json"
    write_explicit(path, arrays, 12, 6)
    start = foa.solve(instance, "greedy", threshold=3.0)
    (tmp_path / "start.json").write_text(start.to_json())
    answer = foa.solve(instance, "3-local", "min-error", start, threshold=3.0, switch_cost=0.5,
                       swap_size=4)
    status, out, err = run_cli("solve", str(path), "--assigner", "3-local", "--objective",
                               "min-error", "--initial", str(tmp_path / "start.json"),
                               "--threshold", "3", "--switch-cost", "0.5", "--param",
                               "swap-size=4")
    assert status == 0, err
    assert without_seconds(answer.to_json()) == without_seconds(out)
    assert answer.num_candidates == int(np.sum(arrays[3] <= 3.0))
    assert "reassignments" in answer.stats


def test_bad_options_raise_value_error():
    instance = foa.Candidates(*random_arrays(seed=1), num_sensors=12, num_targets=6)
    with pytest.raises(ValueError, match=r"^foa.solve: assigner: unknown assigner 'nope' \(known: 2-local"):
        foa.solve(instance, "nope")
    with pytest.raises(ValueError, match="foa.solve: objective: unknown objective 'most'"):
        foa.solve(instance, "greedy", "most")
    with pytest.raises(ValueError, match="foa.solve: threshold: must be a number >= 0, got -1"):
        foa.solve(instance, "greedy", threshold=-1)
    with pytest.raises(ValueError, match="takes no parameter 'epsilon'"):
        foa.solve(instance, "greedy", epsilon=0.5)
    with pytest.raises(ValueError, match="needs a scene instance"):
        foa.solve(instance, "line-2approx", "min-error")
    # A parameter's value is a number, not a string or a bool.
    with pytest.raises(ValueError, match=r"^foa.solve: swap_size: must be a number, got '4'$"):
        foa.solve(instance, "3-local", swap_size="4")
    with pytest.raises(ValueError, match=r"^foa.solve: swap_size: must be a number, got True$"):
        foa.solve(instance, "3-local", swap_size=True)
    with pytest.raises(ValueError, match=r"^planner: gap: must be a number, got None$"):
        foa.AttentionPlanner(metric="posterior-det", assigner="lagrangian", gap=None)


def test_registries_match_foa_assigners_and_metrics():
    status, out, _ = run_cli("assigners")
    assert status == 0
    blocks = {}
    for line in out.splitlines():
        if not line.startswith(" "):
            blocks[line] = []
        else:
            blocks[list(blocks)[-1]].append(line.strip())
    assert [info["name"] for info in foa.assigners()] == list(blocks)
    for info in foa.assigners():
        block = blocks[info["name"]]
        assert block[0] == info["description"]
        assert f"objectives: {', '.join(info['objectives'])}" in block
        assert f"exact: {'yes' if info['exact'] else 'no'}" in block
        assert f"needs a scene: {'yes' if info['needs_scene'] else 'no'}" in block
        ratio = next(line for line in block if line.startswith("proven ratio:"))
        for key, label in (("max_tracks_ratio", "max-tracks: OPT count / ours <= "),
                           ("min_error_ratio", "min-error: ours / OPT error <= ")):
            if info[key] is None:
                assert label not in ratio
            else:
                assert label + f"{info[key]:g}" in ratio
        for parameter in info["parameters"]:
            assert any(line.startswith(f"--param {parameter}=X") for line in block)
    status, out, _ = run_cli("metrics")
    names = [line for line in out.splitlines() if not line.startswith(" ")]
    assert [info["name"] for info in foa.metrics()] == names


def test_load_instance_reads_both_forms_and_reports_bad_files(tmp_path):
    arrays = random_arrays(seed=5)
    write_explicit(tmp_path / "explicit.json", arrays, 12, 6)
    loaded = foa.load_instance(str(tmp_path / "explicit.json"))
    assert isinstance(loaded, foa.Candidates) and len(loaded) == len(arrays[0])
    np.testing.assert_array_equal(loaded.tracks["error"], arrays[3])
    sensors, targets = line_scene()
    (tmp_path / "scene.json").write_text(json.dumps({"sensors": sensors, "targets": targets}))
    scene = foa.load_instance(str(tmp_path / "scene.json"))
    assert isinstance(scene, foa.SceneInstance) and scene.metric == "posterior-det"
    assert scene.scene.num_sensors == len(sensors)
    (tmp_path / "bad.json").write_text('{"num_sensors": 2, "num_targets": 1, '
                                       '"tracks": [[0, 2, 0, 1]]}')
    with pytest.raises(ValueError) as error:
        foa.load_instance(str(tmp_path / "bad.json"))
    _, _, err = run_cli("solve", str(tmp_path / "bad.json"))
    assert str(error.value) == err.strip()
