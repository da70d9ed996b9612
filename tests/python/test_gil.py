"""The GIL is released while an assigner runs: two threads solving at once
finish in clearly less than twice the time one thread takes.

One run measures both: one thread making one solve, then two threads
making one each. Each solve is lagrangian stopped by its time limit, a
wall-clock budget, so its length does not depend on the CPU share a busy
machine leaves the process (a CPU-bound solve would: the scheduler's share
is per process group, so two threads of a loaded process get no more CPU
than one). With the GIL released the two budgets run side by side and the
ratio is near 1; with the GIL held the second solve starts when the first
ends and it is at least 2. The bound, 1.5, leaves room for the work after
the budget."""

import threading
import time

import foa
from instances import nearest_sensor_arrays

BUDGET = 0.4  # s


def test_two_threads_solve_in_parallel():
    instance = foa.Candidates(*nearest_sensor_arrays(300, seed=3))
    statuses = []

    def work():
        statuses.append(foa.solve(instance, "lagrangian", "min-error",
                                  time_limit=BUDGET).status)

    start = time.perf_counter()
    work()
    one = time.perf_counter() - start

    threads = [threading.Thread(target=work) for _ in range(2)]
    start = time.perf_counter()
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    two = time.perf_counter() - start
    ratio = two / one
    print(f"one thread {one:.3f} s, two threads {two:.3f} s, ratio {ratio:.2f}")
    # Every solve ran to its budget: the instance is large enough.
    assert statuses == ["time-limit-reached"] * 3
    assert one >= BUDGET
    assert ratio < 1.5
