"""foa.Candidates from numpy arrays: the dtypes read in place, and bad
arrays refused with the one-line message `foa solve` gives the same track
in a file, at the array and position instead of the JSON pointer."""

import json

import numpy as np
import pytest

import foa
from conftest import run_cli


def candidates(a, b, k, e, **counts):
    return foa.Candidates(np.array(a), np.array(b), np.array(k), np.array(e, dtype=float),
                          **counts)


def test_arrays_of_every_accepted_dtype_give_the_same_candidates():
    reference = candidates([0, 2], [1, 3], [0, 1], [0.5, 1.5], num_sensors=4, num_targets=2)
    for dtype in (np.int32, np.int64, np.uint16):
        made = foa.Candidates(np.array([1, 3], dtype=dtype), np.array([0, 2], dtype=dtype),
                              np.array([0, 1], dtype=dtype), np.array([0.5, 1.5]),
                              num_sensors=4, num_targets=2)
        # Either order of a pair is read as sensor_a < sensor_b.
        np.testing.assert_array_equal(made.tracks, reference.tracks)
    strided = np.arange(8, dtype=np.int64)[::2]  # 0, 2, 4, 6: read in place
    made = foa.Candidates(strided, strided + 1, np.zeros(4, dtype=np.int32), np.ones(4))
    assert (made.num_sensors, made.num_targets) == (7 + 1, 1)
    assert list(made.tracks["sensor_b"]) == [1, 3, 5, 7]
    assert made.tracks.flags.writeable is False


@pytest.mark.parametrize("column, row, pointer, message", [
    ("[[0, 1, 0, 0.5], [1, 3, 0, 1.0]]", 1, 1, "sensor index 3 out of range [0, 3)"),
    ("[[0, 1, 0, 0.5], [1, 2, 1, 1.0]]", 1, 2, "target index 1 out of range [0, 1)"),
    ("[[0, 1, 0, -0.5], [1, 2, 0, 1.0]]", 0, 3, "error must be >= 0, got -0.5"),
    ("[[0, 1, 0, 0.5], [1, 2, 0, 2e300]]", 1, 3,
     "error must be <= 1e300 (larger is infinite: leave the track out), got 2e+300"),
])
def test_bad_values_give_foa_solves_message(column, row, pointer, message, tmp_path):
    tracks = json.loads(column)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"num_sensors": 3, "num_targets": 1, "tracks": tracks}))
    status, _, err = run_cli("solve", str(path))
    assert status == 2
    assert err.strip() == f"{path}: /tracks/{row}/{pointer}: {message}"
    a, b, k, e = zip(*tracks)
    name = ["sensor_a", "sensor_b", "target", "error"][pointer]
    with pytest.raises(ValueError) as error:
        candidates(a, b, k, e, num_sensors=3, num_targets=1)
    assert str(error.value) == f"foa.Candidates: {name}[{row}]: {message}"


def test_nan_negative_index_same_sensors_and_duplicates_are_refused():
    with pytest.raises(ValueError, match=r"^foa.Candidates: error\[1\]: error must be >= 0, "
                                         r"got nan$"):
        candidates([0, 1], [1, 2], [0, 0], [0.5, np.nan], num_sensors=3, num_targets=1)
    with pytest.raises(ValueError, match=r"^foa.Candidates: sensor_a\[0\]: sensor index -1 out "
                                         r"of range \[0, 3\)$"):
        candidates([-1], [1], [0], [0.5], num_sensors=3, num_targets=1)
    with pytest.raises(ValueError, match="^foa.Candidates: candidate 0: both sensors are 1; a "
                                         "track needs two different sensors$"):
        candidates([1], [1], [0], [0.5], num_sensors=3, num_targets=1)
    with pytest.raises(ValueError, match=r"^foa.Candidates: candidate 2: duplicates candidate 0 "
                                         r"\(sensors 0 and 1, target 0\)$"):
        candidates([0, 1, 1], [1, 2, 0], [0, 0, 0], [0.5, 0.7, 0.9], num_sensors=3,
                   num_targets=1)


def test_bad_shapes_and_dtypes_are_refused():
    with pytest.raises(ValueError, match="^foa.Candidates: error: has 1 elements and sensor_a 2"):
        candidates([0, 1], [1, 2], [0, 0], [0.5], num_sensors=3, num_targets=1)
    with pytest.raises(ValueError, match="^foa.Candidates: target: must be an integer array, "
                                         "got dtype float64"):
        foa.Candidates(np.array([0]), np.array([1]), np.array([0.0]), np.array([1.0]))
    with pytest.raises(ValueError, match="^foa.Candidates: sensor_b: must be one-dimensional"):
        foa.Candidates(np.array([0]), np.array([[1]]), np.array([0]), np.array([1.0]))
    with pytest.raises(ValueError, match=r"^foa.Candidates: num_sensors: must be an integer in "
                                         r"\[0, 10000000\], got -1"):
        candidates([0], [1], [0], [1.0], num_sensors=-1, num_targets=1)
