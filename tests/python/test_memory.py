"""Memory does not grow over 1,000 solves: each round makes a Candidates
from arrays, solves it, reads every figure and the JSON, and drops them.

RSS is read after 100 warm-up rounds (the allocator's arenas and numpy's
caches have their size by then) and after 1,000 more. The bound is 4 MiB:
a round's candidates take 2,000 x 36 bytes = 70 KiB and its JSON 13 KiB,
so leaking either would add at least 13 MiB over 1,000 rounds, the
candidates 70 MiB; measured growth here is 0."""

import numpy as np

import foa
from conftest import random_arrays


def rss_bytes():
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * 4096


def round_trip(arrays):
    instance = foa.Candidates(*arrays, num_sensors=400, num_targets=200)
    answer = foa.solve(instance, "2-local")
    figures = (answer.tracks.copy(), answer.untracked_targets, answer.stats, answer.to_json())
    assert answer.num_tracks > 0
    return len(figures[3])


def test_rss_stays_flat_over_1000_solves():
    arrays = random_arrays(seed=2, num_sensors=400, num_targets=200, per_target=10)
    assert len(arrays[0]) == 2000
    for _ in range(100):
        round_trip(arrays)
    before = rss_bytes()
    json_bytes = sum(round_trip(arrays) for _ in range(1000))
    growth = rss_bytes() - before
    print(f"RSS growth over 1,000 solves: {growth / 1024:.0f} KiB "
          f"(JSON {json_bytes / 1000:.0f} bytes a round)")
    assert json_bytes / 1000 > 3000
    assert growth < 4 * 2**20
