#!/usr/bin/env bash
# Compare the frequency-response analysis of tlp_surge::response (examples/frc_timing.rs) with the
# same algorithm in numpy (bench/frc_numpy.py): NLvib's Duffing curve at H = 13 with folds, peaks
# and Hill stability at every point (Hill's determinant predicts, Newton on the quadratic
# eigenproblem corrects, as stability::HillMethod::Newton); and the quasi-static sweep kernel (one
# DOP853 call per period until steady) against scipy's solve_ivp DOP853. Runs both sides RUNS
# times (default 3) one after the other, and reports the best of the runs for each side, the
# ratios and the load average. Prints the numbers both must agree on. Not run by CI.
# Usage: bench/compare-response-numpy.sh [RUNS]   (creates a venv in target/venv on first use)
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ROOT"
RUNS="${1:-3}"
VENV=target/venv
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet scipy numpy
fi
cargo build --release --quiet -p tlp-surge --example frc_timing
field() { awk -v k="$1" '$1 == k { print $2 }'; }
RF=() PF=() RS=() PS=()
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for run in $(seq "$RUNS"); do
  RUST_OUT="$(target/release/examples/frc_timing)"
  PY_OUT="$("$VENV/bin/python" bench/frc_numpy.py)"
  RF+=("$(echo "$RUST_OUT" | field frc_seconds)")
  PF+=("$(echo "$PY_OUT" | field frc_seconds)")
  RS+=("$(echo "$RUST_OUT" | field sweep_seconds)")
  PS+=("$(echo "$PY_OUT" | field sweep_seconds)")
  echo "run $run: load $(cut -d' ' -f1 /proc/loadavg); frc rust ${RF[-1]} s numpy ${PF[-1]} s; sweep rust ${RS[-1]} s scipy ${PS[-1]} s"
done
echo "rust:  $(echo "$RUST_OUT" | tr '\n' ' ')"
echo "numpy: $(echo "$PY_OUT" | tr '\n' ' ')"
python3 - "${RF[*]}" "${PF[*]}" "${RS[*]}" "${PS[*]}" "$RUST_OUT" "$PY_OUT" <<'PY'
import sys
rf, pf, rs, ps = (min(map(float, a.split())) for a in sys.argv[1:5])
kv = lambda out: dict(l.split()[:2] for l in out.splitlines() if l.strip())
r, p = kv(sys.argv[5]), kv(sys.argv[6])
for k in ("fold0_omega", "fold1_omega", "peak_omega", "peak_max_abs_x", "multiplier_sum"):
    a, b = float(r[k]), float(p[k])
    print(f"{k}: rust {a:.15f}, numpy {b:.15f} (difference {abs(a - b):.1e})")
for k in ("frc_points", "unstable_points", "sweep_periods"):
    print(f"{k}: rust {r[k]}, numpy {p[k]}")
n = len(sys.argv[1].split())
print(f"FRC (H = 13, folds, peaks, Hill at every point): best of {n}: rust {rf:.3e} s, numpy {pf:.3e} s; ratio {pf / rf:.1f}x")
print(f"sweep kernel (12 frequencies): best of {n}: rust {rs:.3e} s, scipy solve_ivp {ps:.3e} s; ratio {ps / rs:.0f}x")
PY
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
