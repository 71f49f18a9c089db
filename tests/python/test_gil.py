"""Scene.field releases the GIL while it evaluates: a second Python thread keeps running
during a 10^6-point evaluation (the largest pause of its loop is a small part of the call),
and an evaluation in a worker thread gives the same values."""

import threading
import time

import numpy as np

import clay
from conftest import example


def test_a_million_points_run_without_holding_the_gil():
    scene = clay.load_model(example("dancer.model"))
    lo, hi = scene.bounds
    points = lo + (hi - lo) * np.random.default_rng(3).random((1_000_000, 3))
    result = {}

    def evaluate():
        start = time.perf_counter()
        result["values"] = scene.field(points)[0]
        result["seconds"] = time.perf_counter() - start

    worker = threading.Thread(target=evaluate)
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
    # Holding the GIL would block this loop for the whole call (measured: a 0.7 s gap in a
    # 0.7 s call); released, it only waits for a scheduler slice now and then.
    assert result["seconds"] > 0.05, "too quick to tell"
    assert ticks >= 10
    assert gap < 0.5 * result["seconds"], (gap, result["seconds"])
    assert np.count_nonzero(result["values"]) > 0
    assert np.array_equal(result["values"], scene.field(points)[0])
