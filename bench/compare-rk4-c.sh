#!/usr/bin/env bash
# Compare fixed-step RK4 through tlp_surge::solve::integrate (examples/rk4_steps.rs) with a plain
# C loop (bench/rk4.c, gcc -O2) on the paper's Duffing case, same N steps of dt = 1e-3 s.
# Each program runs REPEATS times (alternating, default 3) and the best rate of each is kept,
# which damps the noise of a shared machine. Not run by CI.
# Usage: bench/compare-rk4-c.sh [N] [REPEATS]   (N default 1e8, a multiple of 10)
set -euo pipefail
N="${1:-100000000}"
REPEATS="${2:-3}"
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ROOT"
mkdir -p target/bench
gcc -O2 -o target/bench/rk4 bench/rk4.c -lm
cargo build --release --quiet -p tlp-surge --example rk4_steps
field() { awk -v k="$1" '$1 == k { print $2 }'; }
rs_all=""; c_all=""
for _ in $(seq "$REPEATS"); do
  RUST_OUT="$(target/release/examples/rk4_steps "$N")"
  C_OUT="$(target/bench/rk4 "$N")"
  rs_all="$rs_all $(echo "$RUST_OUT" | field steps_per_second)"
  c_all="$c_all $(echo "$C_OUT" | field steps_per_second)"
done
rs_x="$(echo "$RUST_OUT" | field final_x)"
c_x="$(echo "$C_OUT" | field final_x)"
echo "N = $N steps, dt = 1e-3 s, $REPEATS runs each"
echo "rust steps/s:$rs_all; final x = $rs_x"
echo "c    steps/s:$c_all; final x = $c_x"
python3 - "$rs_x" "$c_x" "$rs_all" "$c_all" <<'PY'
import sys
rx, cx = float(sys.argv[1]), float(sys.argv[2])
rs = max(map(float, sys.argv[3].split()))
cs = max(map(float, sys.argv[4].split()))
diff = abs(rx - cx)
print(f"final x difference {diff:.3e} ({'agree' if diff < 1e-6 else 'DISAGREE'})")
print(f"best: rust {rs:.4e}, c {cs:.4e} steps/s; ratio rust/c = {rs / cs:.3f}")
sys.exit(0 if diff < 1e-6 else 1)
PY
