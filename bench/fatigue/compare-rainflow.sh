#!/usr/bin/env bash
# Counts of `tlp-surge rainflow --cycles --json` against the `rainflow` PyPI package (3.2.0) on
# random series, cycle by cycle in extraction order, exactly (JSON floats are shortest
# round-trip decimals, which Python parses back to the same doubles). Not run by CI; the
# committed fixture crates/tlp-surge/tests/data/rainflow_pypi.json (bench/fatigue/
# rainflow_fixture.py) runs the same comparison in `cargo test`.
# Usage: bench/fatigue/compare-rainflow.sh [SERIES] [POINTS]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
VENV=target/fatigue-venv
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet numpy fatpack==0.7.8 rainflow==3.2.0
fi
cargo build --release --quiet -p tlp-surge-cli
mkdir -p target/fatigue-bench
"$VENV/bin/python" - "${1:-20}" "${2:-20000}" <<'PY'
import json, subprocess, sys
import numpy as np
import rainflow
series, points = int(sys.argv[1]), int(sys.argv[2])
total = 0
for k in range(series):
    rng = np.random.default_rng(k)
    x = rng.standard_normal(points) * 10.0
    if k % 3 == 1:
        x = np.round(x)  # ties and plateaus
    elif k % 3 == 2:
        x = np.cumsum(x)  # a random walk: long diverging residue
    np.save("target/fatigue-bench/rf.npy", x)
    out = subprocess.run(["target/release/tlp-surge", "rainflow", "target/fatigue-bench/rf.npy",
                          "--cycles", "--json"], check=True, capture_output=True, text=True)
    got = [(c["range"], c["mean"], c["count"]) for c in json.loads(out.stdout)["cycles"]]
    want = [(r, m, c) for r, m, c, _, _ in rainflow.extract_cycles(x.tolist())]
    assert got == want, f"series {k}: {len(got)} vs {len(want)} cycles"
    total += len(got)
print(f"{series} series of {points} points: {total} cycles, identical to rainflow "
      f"{rainflow.__version__} (range, mean, count, order)")
PY
