#!/usr/bin/env bash
# Compare fixed-step RK4 through tlp_surge::solve::integrate (examples/rk4_steps.rs) with a plain
# C loop (bench/rk4.c, gcc -O2) on the paper's Duffing case, same N steps of dt = 1e-3 s.
# Usage: bench/compare-rk4-c.sh [N]   (default 1e8; N a multiple of 10). Not run by CI.
set -euo pipefail
N="${1:-100000000}"
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ROOT"
mkdir -p target/bench
gcc -O2 -o target/bench/rk4 bench/rk4.c -lm
cargo build --release --quiet -p tlp-surge --example rk4_steps
RUST_OUT="$(target/release/examples/rk4_steps "$N")"
C_OUT="$(target/bench/rk4 "$N")"
field() { awk -v k="$1" '$1 == k { print $2 }'; }
rs_sps="$(echo "$RUST_OUT" | field steps_per_second)"
c_sps="$(echo "$C_OUT" | field steps_per_second)"
rs_x="$(echo "$RUST_OUT" | field final_x)"
c_x="$(echo "$C_OUT" | field final_x)"
echo "N = $N steps, dt = 1e-3 s"
echo "rust: $rs_sps steps/s, final x = $rs_x"
echo "c:    $c_sps steps/s, final x = $c_x"
python3 - "$rs_x" "$c_x" "$rs_sps" "$c_sps" <<'PY'
import sys
rx, cx, rs, cs = map(float, sys.argv[1:])
diff = abs(rx - cx)
print(f"final x difference {diff:.3e} ({'agree' if diff < 1e-6 else 'DISAGREE'})")
print(f"ratio rust/c steps per second = {rs / cs:.3f}")
sys.exit(0 if diff < 1e-6 else 1)
PY
