#!/usr/bin/env python3
"""Writes crates/tlp-surge/tests/data/rainflow_pypi.json: random series and the cycles that the
`rainflow` PyPI package (3.2.0, ASTM E1049-85 5.4.4) extracts from them, in extraction order.

Floats are stored as their IEEE-754 bit patterns (u64 integers) so the Rust test compares them
bit for bit without any decimal round trip. Run with the venv of bench/fatigue/compare-rainflow.sh:
    target/fatigue-venv/bin/python bench/fatigue/rainflow_fixture.py
"""
import json, random, struct, sys
import rainflow

assert rainflow.__version__ == "3.2.0", rainflow.__version__

def bits(x):
    return struct.unpack("<Q", struct.pack("<d", float(x)))[0]

rng = random.Random(20261214)
cases = []
for kind in ["gauss", "gauss", "integers", "random_walk", "plateaus"]:
    n = 400
    if kind == "gauss":
        s = [rng.gauss(0.0, 10.0) for _ in range(n)]
    elif kind == "integers":  # many ties in values and in ranges
        s = [float(rng.randint(-5, 5)) for _ in range(n)]
    elif kind == "random_walk":
        x, s = 0.0, []
        for _ in range(n):
            x += rng.gauss(0.0, 1.0)
            s.append(x)
    else:  # plateaus: runs of repeated values
        s = []
        while len(s) < n:
            s += [float(rng.randint(-3, 3))] * rng.randint(1, 4)
        s = s[:n]
    cycles = [[bits(r), bits(m), c] for r, m, c, _, _ in rainflow.extract_cycles(s)]
    cases.append({"kind": kind, "series": [bits(x) for x in s], "cycles": cycles})

out = sys.argv[1] if len(sys.argv) > 1 else "crates/tlp-surge/tests/data/rainflow_pypi.json"
with open(out, "w") as f:
    json.dump({"generator": "bench/fatigue/rainflow_fixture.py", "rainflow_version": "3.2.0",
               "cases": cases}, f, separators=(",", ":"))
print(f"wrote {out}: {sum(len(c['cycles']) for c in cases)} cycles in {len(cases)} series")
