"""GIL-release speed-up of the Python bindings: N runs of tlp_surge.free in N threads against
the same N runs one after the other, with N processes as the machine's own ceiling, same run.

    scripts/test                                   # builds target/py-venv
    target/py-venv/bin/python bench/python-gil.py  # prints the ratios

A ratio is wall time / serial wall time for the same N runs (1/N is perfect scaling; with the GIL
held, threads would give about 1.0). Timing on a shared machine is noisy: read the best of reps.
"""

from __future__ import annotations

import argparse
import functools
import multiprocessing
import threading
import time

import tlp_surge


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=2, help="runs (threads, processes)")
    parser.add_argument("--reps", type=int, default=5)
    parser.add_argument("--duration", type=float, default=2000.0, help="record length [s]")
    args = parser.parse_args()
    task = functools.partial(tlp_surge.free, methods=["rk4"], duration=args.duration)

    def timed(f: object) -> float:
        start = time.perf_counter()
        f()  # type: ignore[operator]
        return time.perf_counter() - start

    def threads() -> None:
        ts = [threading.Thread(target=task) for _ in range(args.runs)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()

    rows = []
    with multiprocessing.get_context("spawn").Pool(args.runs) as pool:
        pool.starmap(task, [()] * args.runs)
        for _ in range(args.reps):
            serial = timed(lambda: [task() for _ in range(args.runs)])
            th = timed(threads)
            pr = timed(lambda: pool.starmap(task, [()] * args.runs))
            rows.append((serial, th / serial, pr / serial))
    print(f"{args.runs} runs of free(methods=['rk4'], duration={args.duration}) per rep")
    print(f"{'serial [s]':>11} {'threads/serial':>15} {'processes/serial':>17}")
    for s, t, p in rows:
        print(f"{s:11.3f} {t:15.3f} {p:17.3f}")
    best_t = min(r[1] for r in rows)
    best_p = min(r[2] for r in rows)
    print(f"best: threads {best_t:.3f} (speed-up {1 / best_t:.2f}x), processes {best_p:.3f} "
          f"(speed-up {1 / best_p:.2f}x)")


if __name__ == "__main__":
    main()
