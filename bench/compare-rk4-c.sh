#!/usr/bin/env bash
# Compare fixed-step RK4 on the paper's Duffing case, same N steps of dt = 1e-3 s, three ways:
#   library: tlp_surge::solve::integrate (examples/rk4_steps.rs; its own timer around the call);
#   cli:     the whole `tlp-surge free --method rk4 ...` process (wall clock, process start,
#            argument parsing, the spectrum of the 11 output samples and the JSON included);
#   c:       a plain C loop (bench/rk4.c, gcc -O2).
# The CLI goes through report::run_analysis, which dispatches once on the equation's type, so
# its integration loop is the library's: the cli/library ratio should be within 10% of 1.
# Each program runs REPEATS times (alternating, default 3) and the best rate of each is kept,
# which damps the noise of a shared machine. Wall clock on a loaded machine still scatters by
# ~10%, so when valgrind is installed the script also counts the instructions of both whole
# processes at 1e6 steps (callgrind), which do not depend on the load. Not run by CI.
# Usage: bench/compare-rk4-c.sh [N] [REPEATS]   (N default 1e8, a multiple of 10)
set -euo pipefail
N="${1:-100000000}"
REPEATS="${2:-3}"
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ROOT"
mkdir -p target/bench
gcc -O2 -o target/bench/rk4 bench/rk4.c -lm
cargo build --release --quiet -p tlp-surge --example rk4_steps
cargo build --release --quiet -p tlp-surge-cli
field() { awk -v k="$1" '$1 == k { print $2 }'; }
DURATION="$(python3 -c "print(repr($N * 1e-3))")"
# The output step must resolve the motion (the CLI refuses aliased records: pi/output_dt at least
# twice the exact frequency 1.17 rad/s), so the CLI samples every 1.25 s: 1250 steps per sample.
OUTPUT_DT=1.25
rs_all=""; c_all=""; cli_all=""
for _ in $(seq "$REPEATS"); do
  RUST_OUT="$(target/release/examples/rk4_steps "$N")"
  C_OUT="$(target/bench/rk4 "$N")"
  CLI_OUT="$(python3 - "$N" "$DURATION" "$OUTPUT_DT" <<'PY'
import json, subprocess, sys, time
n, duration, output_dt = int(float(sys.argv[1])), sys.argv[2], sys.argv[3]
cmd = ["target/release/tlp-surge", "free", "--method", "rk4", "--dt", "1e-3",
       "--duration", duration, "--output-dt", output_dt, "--spectrum", "paper", "--json",
       "--max-steps", str(n)]
t0 = time.perf_counter()
out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
seconds = time.perf_counter() - t0
doc = json.loads(out)
rk4 = doc["methods"]["rk4"]
assert rk4["stats"]["steps"] == n, rk4["stats"]
print(f"steps_per_second {n / seconds:.6e}")
print(f"final_x {rk4['samples'][-1]['x']:.15e}")
PY
)"
  rs_all="$rs_all $(echo "$RUST_OUT" | field steps_per_second)"
  c_all="$c_all $(echo "$C_OUT" | field steps_per_second)"
  cli_all="$cli_all $(echo "$CLI_OUT" | field steps_per_second)"
done
rs_x="$(echo "$RUST_OUT" | field final_x)"
c_x="$(echo "$C_OUT" | field final_x)"
cli_x="$(echo "$CLI_OUT" | field final_x)"
echo "N = $N steps, dt = 1e-3 s, $REPEATS runs each"
echo "library steps/s:$rs_all; final x = $rs_x"
echo "cli     steps/s:$cli_all; final x = $cli_x"
echo "c       steps/s:$c_all; final x = $c_x"
python3 - "$rs_x" "$c_x" "$cli_x" "$rs_all" "$c_all" "$cli_all" <<'PY'
import sys
rx, cx, lx = map(float, sys.argv[1:4])
rs, cs, ls = (max(map(float, a.split())) for a in sys.argv[4:7])
diff = abs(rx - cx)
same = rx == lx
print(f"final x difference rust - c {diff:.3e} ({'agree' if diff < 1e-6 else 'DISAGREE'}); "
      f"cli {'bitwise equal to' if same else 'DIFFERS from'} library")
print(f"best: library {rs:.4e}, cli {ls:.4e}, c {cs:.4e} steps/s")
print(f"ratio library/c = {rs / cs:.3f}; cli/library = {ls / rs:.3f} "
      f"({'within' if abs(ls / rs - 1) <= 0.10 else 'NOT within'} 10%)")
sys.exit(0 if diff < 1e-6 and same else 1)
PY
if command -v valgrind > /dev/null; then
  ir() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 >/dev/null \
    | awk '/Collected/ { print $4 }'; }
  lib_ir="$(ir target/release/examples/rk4_steps 1000000)"
  cli_ir="$(ir target/release/tlp-surge free --method rk4 --dt 1e-3 --duration 1000.0 \
    --output-dt 1.25 --spectrum paper --json)"
  python3 -c "l, c = $lib_ir, $cli_ir; print(f'instructions at 1e6 steps (whole process): library {l}, cli {c}; cli/library = {c / l:.4f}')"
fi
