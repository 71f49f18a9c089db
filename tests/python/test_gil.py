# SPDX-License-Identifier: Apache-2.0
"""Scene.field releases the GIL while it evaluates: a second Python thread keeps running
during a 10^6-point evaluation (the largest pause of its loop is a small part of the call),
and an evaluation in a worker thread gives the same values."""

import threading
import time

import numpy as np

import clay
from clay_support import example


def pauses_during(call):
    """Runs call() in a worker thread while this thread ticks; returns (the call's seconds,
    the longest pause between ticks, ticks, the call's result)."""
    result = {}

    def work():
        start = time.perf_counter()
        result["value"] = call()
        result["seconds"] = time.perf_counter() - start

    worker = threading.Thread(target=work)
    ticks, gap = 0, 0.0
    worker.start()
    last = time.perf_counter()
    while worker.is_alive():
        now = time.perf_counter()
        gap = max(gap, now - last)
        last = now
        ticks += 1
        time.sleep(0.001)
    worker.join()
    return result["seconds"], gap, ticks, result["value"]


def test_a_million_points_run_without_holding_the_gil():
    scene = clay.load_model(example("dancer.model"))
    lo, hi = scene.bounds
    points = lo + (hi - lo) * np.random.default_rng(3).random((1_000_000, 3))
    # Holding the GIL would block this thread for the whole call, every time (measured: a
    # 0.73 s pause in a 0.74 s call, one tick). Released, it only waits for the scheduler
    # now and then. The call's length depends on the machine (0.04 s on a fast one), so the
    # judgement is relative: several ticks, none pausing for half the call. On a machine
    # loaded by other jobs one try may be unlucky, so three are allowed.
    tries = []
    for _ in range(3):
        seconds, gap, ticks, values = pauses_during(lambda: scene.field(points)[0])
        tries.append((seconds, gap, ticks))
        if ticks >= 5 and gap < 0.5 * seconds:
            break
    else:
        raise AssertionError(f"the main thread was blocked: (seconds, pause, ticks) {tries}")
    assert np.count_nonzero(values) > 0
    assert np.array_equal(values, scene.field(points)[0])
