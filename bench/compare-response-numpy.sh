#!/usr/bin/env bash
# Compare the frequency-response analysis of tlp_surge::response (examples/frc_timing.rs) with the
# same algorithm in numpy (bench/frc_numpy.py): NLvib's Duffing curve at H = 13 with folds, peaks
# and Hill stability at every point; and the quasi-static sweep kernel (one DOP853 call per
# period until steady) against scipy's solve_ivp DOP853. Prints both outputs and the speed
# ratios. Not run by CI.
# Usage: bench/compare-response-numpy.sh   (creates a venv in target/venv on first use)
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ROOT"
VENV=target/venv
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet scipy numpy
fi
cargo build --release --quiet -p tlp-surge --example frc_timing
RUST_OUT="$(target/release/examples/frc_timing)"
PY_OUT="$("$VENV/bin/python" bench/frc_numpy.py)"
field() { awk -v k="$1" '$1 == k { print $2 }'; }
echo "rust:  $(echo "$RUST_OUT" | tr '\n' ' ')"
echo "numpy: $(echo "$PY_OUT" | tr '\n' ' ')"
python3 - "$(echo "$RUST_OUT" | field frc_seconds)" "$(echo "$PY_OUT" | field frc_seconds)" \
  "$(echo "$RUST_OUT" | field sweep_seconds)" "$(echo "$PY_OUT" | field sweep_seconds)" \
  "$(echo "$RUST_OUT" | field fold0_omega)" "$(echo "$PY_OUT" | field fold0_omega)" <<'PY'
import sys
rf, pf, rs, ps, f0r, f0p = map(float, sys.argv[1:])
print(f"upper fold: rust {f0r:.15f}, numpy {f0p:.15f} (difference {abs(f0r - f0p):.1e} rad/s)")
print(f"FRC (H = 13, folds, peaks, Hill at every point): rust {rf:.3e} s, numpy {pf:.3e} s; ratio {pf / rf:.1f}x")
print(f"sweep kernel (12 frequencies): rust {rs:.3e} s, scipy solve_ivp {ps:.3e} s; ratio {ps / rs:.0f}x")
PY
