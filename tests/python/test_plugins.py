"""A runtime plugin loads into the module's registries; its metric and
assigner then work by name, and a second load is refused as `foa` refuses
it."""

import numpy as np
import pytest

import foa
from conftest import EXAMPLE_PLUGIN, run_cli


def test_example_plugin_loads_and_its_names_work():
    assert "first-fit" not in [info["name"] for info in foa.assigners()]
    foa.load_plugin(EXAMPLE_PLUGIN)
    assert "first-fit" in [info["name"] for info in foa.assigners()]
    assert "long-range-penalty" in [info["name"] for info in foa.metrics()]
    status, out, _ = run_cli("assigners", "--plugin", EXAMPLE_PLUGIN)
    assert status == 0 and "first-fit" in out

    instance = foa.Candidates(np.array([0, 1, 2]), np.array([1, 2, 3]), np.array([0, 1, 1]),
                              np.array([0.5, 0.2, 0.1]), num_sensors=4, num_targets=2)
    answer = foa.solve(instance, "first-fit")
    assert answer.status == "solved"
    assert answer.num_tracks >= 1
    scene = foa.Scene(sensors=[{"kind": "bearing", "position": [x, 0]} for x in (0, 3, 6)])
    ranked = foa.solve(foa.SceneInstance(scene, [[3, 4]], "long-range-penalty"), "exact")
    assert ranked.num_tracks == 1

    with pytest.raises(ValueError, match="--plugin: registration failed: .* is registered "
                                         "already"):
        foa.load_plugin(EXAMPLE_PLUGIN)
    with pytest.raises(ValueError, match="^no/such.so: --plugin: no such file$"):
        foa.load_plugin("no/such.so")
