"""CPU time of the long-term fatigue study on a 2-worker Dask LocalCluster against the serial CLI.

The study of examples/dask_fatigue.py (FULL: 6 sea states x 40 seeds of 3-hour records on the
MIT/NREL case, or --quick), once by `tlp-surge fatigue --threads 1` (CPU time of the child
process, getrusage) and once on a LocalCluster of 2 single-threaded worker processes, one task
per sea state (`fatigue_sea_state`), reduced by `fatigue_combine`. The Dask figure is the CPU
time the workers spend from the first task to the last (psutil, per worker process) plus this
process's (client and scheduler) over the same span; the cluster's start-up (importing Dask
and tlp_surge in every worker) is printed apart. The results must be equal bit for bit.

Usage (after `pip install "./crates/tlp-surge-py[dask]"` and `cargo build --release`):
    python bench/fatigue/dask-vs-serial.py [--quick] [--bin target/release/tlp-surge]
Not run by CI.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))

import dask_fatigue as ex  # noqa: E402  (the example's study and task functions)


def cpu_self() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def serial_cli(binary: str, study: ex.Study) -> tuple[float, dict]:
    with tempfile.TemporaryDirectory() as d:
        scatter = Path(d) / "scatter.csv"
        scatter.write_text(
            "hs,tp,probability\n" + "".join(f"{h},{t},{p}\n" for h, t, p in study.scatter)
        )
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        out = subprocess.run(
            [binary, "fatigue", "--case", str(ex.CASE), "--scatter", str(scatter),
             "--seeds", str(study.seeds), "--duration", str(study.duration),
             "--seed", str(study.seed), "--threads", "1", "--json"],
            check=True, capture_output=True, text=True,
        ).stdout
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, json.loads(out)


def dask_study(study: ex.Study, workers: int) -> tuple[float, float, object]:
    import psutil
    from distributed import Client, LocalCluster

    t0 = cpu_self()
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    client = Client(cluster)
    try:
        client.run(lambda: __import__("tlp_surge") and None)  # warm: imports done
        pids = list(client.run(os.getpid).values())
        procs = [psutil.Process(p) for p in pids]

        def cpu_workers() -> float:
            return sum(sum(p.cpu_times()[:2]) for p in procs)

        w0, s0 = cpu_workers(), cpu_self()
        startup = (s0 - t0) + w0
        result = ex.distributed_study(client, str(ex.CASE), study)
        workers_cpu, client_cpu = cpu_workers() - w0, cpu_self() - s0
        print(f"  (workers {workers_cpu:.2f} s, client and scheduler {client_cpu:.2f} s)")
        study_cpu = workers_cpu + client_cpu
    finally:
        client.close()
        cluster.close()
    return study_cpu, startup, result


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--bin", default=str(ROOT / "target" / "release" / "tlp-surge"))
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    study = ex.QUICK if args.quick else ex.FULL
    records = len(study.scatter) * study.seeds
    serial_cpu, doc = serial_cli(args.bin, study)
    dask_cpu, startup, result = dask_study(study, args.workers)
    reference = ex.serial(str(ex.CASE), study)
    same = ex.same(result, reference)
    same_cli = result.annual_damage == doc["annual_damage"]
    print(f"{records} records ({len(study.scatter)} sea states x {study.seeds} seeds "
          f"of {study.duration:g} s)")
    print(f"serial CLI, 1 thread : CPU {serial_cpu:7.2f} s")
    print(f"Dask, {args.workers} workers     : CPU {dask_cpu:7.2f} s for the study "
          f"({dask_cpu / serial_cpu:.2f}x the serial CLI); cluster start-up {startup:.2f} s "
          f"CPU more")
    print(f"results: Dask == serial Python bit for bit: {same}; annual damage == CLI's: "
          f"{same_cli}")
    return 0 if same and same_cli else 1


if __name__ == "__main__":
    sys.exit(main())
