"""Threads from Python (concurrent.futures) give the same results as serial calls: the GIL
is released, and a trial owns everything it makes."""
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import gyrorig

SEEDS = [3, 4, 5, 6]


def one(scene, seed):
    trial = gyrorig.simulate(scene, sensor_seed=seed)
    cal = gyrorig.calibrate(trial, bootstrap_replicates=100)
    return trial.recording["idg300_gyro_y_V"].copy(), cal.to_dict()


def test_threads_equal_serial(paper_scene):
    serial = [one(paper_scene, s) for s in SEEDS]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(lambda s: one(paper_scene, s), SEEDS))
    for (v1, d1), (v2, d2) in zip(serial, threaded):
        assert np.array_equal(v1, v2)
        assert d1 == d2
    # Different seeds give different recordings: the comparison above could fail.
    assert not np.array_equal(serial[0][0], serial[1][0])


def test_uncached_physics_in_threads_equal(paper_scene):
    with ThreadPoolExecutor(max_workers=2) as pool:
        a, b = pool.map(lambda _: gyrorig.simulate(paper_scene, cache=False), range(2))
    assert np.array_equal(a.truth["theta_deg"], b.truth["theta_deg"])


def test_the_gil_is_released_during_a_call(paper_scene):
    # While one thread is inside simulate, another runs Python: it could not if the call held
    # the GIL (no tick of its clock would fall inside the call), whatever the cores.
    import threading
    import time
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    ticker = threading.Thread(target=tick)
    ticker.start()
    time.sleep(0.02)
    start = time.perf_counter()
    gyrorig.simulate(paper_scene, cache=False)  # about 0.2 s of physics
    end = time.perf_counter()
    done.set()
    ticker.join()
    assert end - start > 0.06
    inside = [t for t in ticks if start + 0.02 < t < end - 0.02]
    assert len(inside) >= 5, (len(inside), end - start)


def _child_samples(queue):
    scene = gyrorig.load_scene(set={"trial.max_duration_s": 10})
    queue.put(gyrorig.simulate(scene, cache=False).recording["t_s"].size)


def test_a_forked_child_runs_calls_after_its_parent_did():
    # Long calls run on kept worker threads (python/src/workers.hpp); a forked child has none
    # of them and must start its own rather than wait for its parent's forever.
    import multiprocessing
    scene = gyrorig.load_scene(set={"trial.max_duration_s": 10})
    samples = gyrorig.simulate(scene, cache=False).recording["t_s"].size
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    child = ctx.Process(target=_child_samples, args=(queue,))
    child.start()
    child.join(60)
    if child.is_alive():
        child.kill()
        pytest.fail("the forked child's call never finished")
    assert child.exitcode == 0
    assert queue.get(timeout=5) == samples
