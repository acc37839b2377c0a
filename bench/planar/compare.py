#!/usr/bin/env python3
"""Whole-process CPU time of the planar commands, one or two binaries measured in one
interleaved run (the machine is shared: absolute figures are noisy, the ratios are the result).

For each binary:
- `modes` on the MIT/NREL planar case,
- `rao --points 300 --hs 6 --tp 10 --json` on it (issue 20's "300-frequency rao"),
- `fatigue --model planar --seeds 1` whole process (the sea state's set-up plus one record),
- the planar record of `fatigue --model planar` (3-hour JONSWAP Hs 6 m, Tp 10 s at 0.1 s,
  one thread): the CPU time of a run of SEEDS_B seeds minus one of SEEDS_A seeds, divided by
  SEEDS_B - SEEDS_A (the sea state's set-up is paid once in both and cancels).

CPU time is user + system of the child process (getrusage RUSAGE_CHILDREN deltas). Each
figure is the median over ROUNDS rounds; in a round every binary runs once, in alternating
order. Prints the figures, the ratio old/new of each, and the issue targets (modes and rao
under 50 ms, a record under 0.1 s = 600 per CPU-minute; issue 23: 2,000 per CPU-minute).

Usage: compare.py [--rounds N] [--record-rounds N] [--seeds A,B] NEW [OLD]
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CASE = os.path.join(ROOT, "cases", "mit-nrel-5mw-tlp-planar.toml")


def cpu_of(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def record_case():
    os.makedirs(os.path.join(ROOT, "target", "planar-bench"), exist_ok=True)
    out = os.path.join(ROOT, "target", "planar-bench", "planar-dt0.1.toml")
    lines = open(CASE).read().splitlines()
    fixed = [("dt_s = 0.1" if ln.startswith("dt_s = 0.25 ") else ln) for ln in lines]
    if "dt_s = 0.1" not in fixed:
        sys.exit("the case's [sea] dt_s = 0.25 line was not found")
    open(out, "w").write("\n".join(fixed) + "\n")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=15, help="rounds of modes and rao (0: none)")
    ap.add_argument("--record-rounds", type=int, default=3,
                    help="rounds of the record runs (0: no record figure)")
    ap.add_argument("--seeds", default="2,10", help="SEEDS_A,SEEDS_B of the record figure")
    ap.add_argument("new")
    ap.add_argument("old", nargs="?")
    a = ap.parse_args()
    bins = [("new", a.new)] + ([("old", a.old)] if a.old else [])
    sa, sb = map(int, a.seeds.split(","))
    rcase = record_case()
    cmds = {
        "modes": lambda b: [b, "modes", "--case", CASE],
        "rao": lambda b: [b, "rao", "--case", CASE, "--hs", "6", "--tp", "10",
                          "--points", "300", "--json"],
    }
    rec = lambda b, s: [b, "fatigue", "--model", "planar", "--case", rcase, "--hs", "6",
                        "--tp", "10", "--duration", "10800", "--seeds", str(s),
                        "--threads", "1", "--json"]
    times = {(name, what): [] for name, _ in bins
             for what in ["modes", "rao", "one-seed", "record"]}
    cmds["one-seed"] = lambda b: rec(b, 1)
    for r in range(a.rounds):
        order = bins if r % 2 == 0 else bins[::-1]
        for what, mk in cmds.items():
            for name, b in order:
                times[(name, what)].append(cpu_of(mk(b)))
    for r in range(a.record_rounds):
        order = bins if r % 2 == 0 else bins[::-1]
        for name, b in order:
            ta = cpu_of(rec(b, sa))
            tb = cpu_of(rec(b, sb))
            times[(name, "record")].append((tb - ta) / (sb - sa))
    med = {k: statistics.median(v) for k, v in times.items() if v}
    print(f"MIT/NREL planar case; medians of {a.rounds} rounds (modes, rao) and "
          f"{a.record_rounds} rounds (record: ({sb} - {sa} seeds) / {sb - sa}), CPU time "
          "user + system, whole process, interleaved")
    for what, unit, target in [("modes", "ms", 50.0), ("rao", "ms", 50.0),
                               ("one-seed", "ms", None), ("record", "ms", 100.0)]:
        if (bins[0][0], what) not in med:
            continue
        for name, _ in bins:
            t = med[(name, what)] * 1e3
            extra = f" = {60e3 / t:.0f} records per CPU-minute" if what == "record" else ""
            goal = f" (target {target:.0f} ms: {target / t:.2f}x of it)" if target else ""
            print(f"  {what:8s} {name}: {t:7.1f} {unit}{extra}{goal}")
        if a.old:
            ratio = med[("old", what)] / med[("new", what)]
            print(f"  {what:8s} old/new = {ratio:.3f}")


if __name__ == "__main__":
    main()
