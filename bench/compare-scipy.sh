#!/usr/bin/env bash
# Compare DOP853 through tlp_surge::solve::integrate (examples/dop853_accuracy.rs) with scipy's
# solve_ivp DOP853 (bench/dop853_scipy.py) on the paper's free Duffing case over [0, 1000] s:
# time per solve and max error against the exact cn solution. Not run by CI.
# Usage: bench/compare-scipy.sh   (creates a venv in target/venv on first use)
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ROOT"
VENV=target/venv
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet scipy numpy
fi
cargo build --release --quiet -p tlp-surge --example dop853_accuracy
RUST_OUT="$(target/release/examples/dop853_accuracy)"
PY_OUT="$("$VENV/bin/python" bench/dop853_scipy.py)"
field() { awk -v k="$1" '$1 == k { print $2 }'; }
echo "rust:  $(echo "$RUST_OUT" | tr '\n' ' ')"
echo "scipy: $(echo "$PY_OUT" | tr '\n' ' ')"
rs_t="$(echo "$RUST_OUT" | field seconds_per_solve)"
py_t="$(echo "$PY_OUT" | field seconds_per_solve)"
rs_e="$(echo "$RUST_OUT" | field max_error_x)"
py_e="$(echo "$PY_OUT" | field max_error_x)"
python3 - "$rs_t" "$py_t" "$rs_e" "$py_e" <<'PY'
import sys
rt, pt, re, pe = map(float, sys.argv[1:])
print(f"max error vs exact cn: rust {re:.3e}, scipy {pe:.3e}")
print(f"time per solve: rust {rt:.3e} s, scipy {pt:.3e} s; speed ratio rust/scipy = {pt / rt:.1f}x")
PY
