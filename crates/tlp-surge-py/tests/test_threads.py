"""The GIL is released during long computations: another Python thread makes progress while
free() runs, and two threads finish two runs faster than one thread runs them in turn.

The speed-up test compares against two processes doing the same work in the same run: when
even those are not faster (a 2-core machine busy with other jobs), it is skipped, not failed.
"""

from __future__ import annotations

import functools
import multiprocessing
import os
import threading
import time
from typing import Callable, List

import numpy as np
import pytest

import tlp_surge


def work() -> tlp_surge.Run:
    return tlp_surge.free(methods=["rk4"], duration=2000.0)


def cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def count_while(task: Callable[[], object]) -> tuple[int, float]:
    """Runs `task` in a thread and counts pure-Python loop iterations in this one meanwhile."""
    done = threading.Event()

    def target() -> None:
        task()
        done.set()

    t = threading.Thread(target=target)
    n = 0
    start = time.perf_counter()
    t.start()
    while not done.is_set():
        n += 1
    elapsed = time.perf_counter() - start
    t.join()
    return n, elapsed


def loop_rate() -> float:
    n, end = 0, time.perf_counter() + 0.2
    while time.perf_counter() < end:
        n += 1
    return n / 0.2


def test_other_threads_run_during_a_computation() -> None:
    rate = loop_rate()
    n, elapsed = count_while(work)
    # With the GIL held the main thread would get at most a few 5 ms switch intervals; released,
    # it runs at close to its full rate (the loop above also calls perf_counter, so it is slower).
    print(f"main-thread loop ran at {n / (rate * elapsed):.2f} of its own rate")
    assert n > 0.5 * rate * elapsed, (n, rate, elapsed)


def test_threads_produce_the_serial_results() -> None:
    results: List[tlp_surge.Run] = []
    threads = [threading.Thread(target=lambda: results.append(work())) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    serial = work().methods["rk4"].x
    for r in results:
        np.testing.assert_array_equal(r.methods["rk4"].x, serial)


def timed(f: Callable[[], object]) -> float:
    start = time.perf_counter()
    f()
    return time.perf_counter() - start


def in_threads() -> None:
    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


@pytest.mark.skipif(cores() < 2, reason="needs 2 cores")
def test_two_threads_faster_than_one() -> None:
    task = functools.partial(tlp_surge.free, methods=["rk4"], duration=2000.0)
    thread_ratios, process_ratios = [], []
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pool.map(task, [])  # start the workers
        pool.starmap(task, [(), ()])  # and import tlp_surge in both
        for _ in range(3):
            serial = timed(lambda: (work(), work()))
            thread_ratios.append(timed(in_threads) / serial)
            process_ratios.append(timed(lambda: pool.starmap(task, [(), ()])) / serial)
    t, p = min(thread_ratios), min(process_ratios)
    print(f"2 runs, time / serial time (best of 3): 2 threads {t:.3f}, 2 processes {p:.3f}")
    if p > 0.7:
        pytest.skip(f"the machine gives no parallel speed-up now: 2 processes take {p:.2f} of serial")
    assert t < 0.8, (thread_ratios, process_ratios)
