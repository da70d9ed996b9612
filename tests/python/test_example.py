"""examples/python/track.py, the README's Python loop, runs as printed: a
line per step with at most every target tracked and a PNG of the scene and
the valid tracks per step."""

import os
import re
import subprocess
import sys
from pathlib import Path

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "python" / "track.py"


def test_track_runs_and_draws(tmp_path):
    picture = tmp_path / "track.png"
    run = subprocess.run([sys.executable, str(EXAMPLE), "--steps", "4", "--out", str(picture)],
                         capture_output=True, text=True, env=os.environ, timeout=120)
    assert run.returncode == 0, run.stderr
    steps = re.findall(r"^step +(\d+): (\d+) of (\d+) tracked, (\d+) candidates", run.stdout,
                       re.MULTILINE)
    assert [int(step) for step, *_ in steps] == [1, 2, 3, 4]
    for _, tracked, targets, candidates in steps:
        assert int(targets) == 10
        assert 0 < int(tracked) <= 10 and int(candidates) >= int(tracked)
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
