#!/usr/bin/env bash
# Compare the frequency-response analysis of tlp_surge::response (examples/frc_timing.rs) with the
# same algorithm in numpy (bench/frc_numpy.py): NLvib's Duffing curve at H = 13 with folds, peaks
# and Hill stability at every point (Hill's determinant predicts, Newton on the quadratic
# eigenproblem corrects, as stability::HillMethod::Newton); and the quasi-static sweep kernel (one
# DOP853 call per period until steady) against scipy's solve_ivp DOP853. Runs both sides RUNS
# times (default 3) one after the other, and reports the best of the runs for each side, the
# ratios and the load average. The FRC is timed both as wall time (frc_seconds) and as CPU time
# (frc_cpu_seconds: on a shared machine the wall time also counts the time the process waits
# for a core). Then the whole processes, CPU time (user + system) from start to exit: the CLI
# `tlp-surge response` on NLvib's example at H = 13 (which also checks every point's Hill
# multipliers against Floquet's by DOP853, computes the backbone and prints the JSON) against
# `python bench/frc_numpy.py --frc-once` (interpreter start-up, numpy/scipy imports, one FRC),
# interleaved, RUNS x 5 each, the median of each side. Prints the numbers both must agree on.
# Not run by CI.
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
cargo build --release --quiet -p tlp-surge --example frc_timing -p tlp-surge-cli
field() { awk -v k="$1" '$1 == k { print $2 }'; }
RF=() PF=() RS=() PS=() RC=() PC=()
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for run in $(seq "$RUNS"); do
  RUST_OUT="$(target/release/examples/frc_timing)"
  PY_OUT="$("$VENV/bin/python" bench/frc_numpy.py)"
  RF+=("$(echo "$RUST_OUT" | field frc_seconds)")
  RC+=("$(echo "$RUST_OUT" | field frc_cpu_seconds)")
  PC+=("$(echo "$PY_OUT" | field frc_cpu_seconds)")
  PF+=("$(echo "$PY_OUT" | field frc_seconds)")
  RS+=("$(echo "$RUST_OUT" | field sweep_seconds)")
  PS+=("$(echo "$PY_OUT" | field sweep_seconds)")
  echo "run $run: load $(cut -d' ' -f1 /proc/loadavg); frc rust ${RF[-1]} s numpy ${PF[-1]} s; sweep rust ${RS[-1]} s scipy ${PS[-1]} s"
done
echo "rust:  $(echo "$RUST_OUT" | tr '\n' ' ')"
echo "numpy: $(echo "$PY_OUT" | tr '\n' ' ')"
python3 - "${RF[*]}" "${PF[*]}" "${RS[*]}" "${PS[*]}" "$RUST_OUT" "$PY_OUT" "${RC[*]}" "${PC[*]}" <<'PY'
import sys
rf, pf, rs, ps = (min(map(float, a.split())) for a in sys.argv[1:5])
rc, pc = (min(map(float, a.split())) for a in sys.argv[7:9])
kv = lambda out: dict(l.split()[:2] for l in out.splitlines() if l.strip())
r, p = kv(sys.argv[5]), kv(sys.argv[6])
for k in ("fold0_omega", "fold1_omega", "peak_omega", "peak_max_abs_x", "multiplier_sum"):
    a, b = float(r[k]), float(p[k])
    print(f"{k}: rust {a:.15f}, numpy {b:.15f} (difference {abs(a - b):.1e})")
for k in ("frc_points", "unstable_points", "sweep_periods"):
    print(f"{k}: rust {r[k]}, numpy {p[k]}")
n = len(sys.argv[1].split())
print(f"FRC (H = 13, folds, peaks, Hill at every point): best of {n}: rust {rf:.3e} s, numpy {pf:.3e} s; ratio {pf / rf:.1f}x")
print(f"FRC CPU time: best of {n}: rust {rc:.3e} s, numpy {pc:.3e} s; ratio {pc / rc:.1f}x")
print(f"sweep kernel (12 frequencies): best of {n}: rust {rs:.3e} s, scipy solve_ivp {ps:.3e} s; ratio {ps / rs:.0f}x")
PY
python3 - "$RUNS" "$VENV/bin/python" <<'PY'
import resource, statistics, subprocess, sys
runs, py = int(sys.argv[1]), sys.argv[2]
cli = ["target/release/tlp-surge", "response", "--wn", "1", "--eps", "0.1", "--zeta", "0.025",
       "--force", "0.18", "--omega-from", "0.5", "--omega-to", "1.6", "--harmonics", "13", "--json"]
numpy = [py, "bench/frc_numpy.py", "--frc-once"]
def cpu(cmd):
    # getrusage counts in microseconds (os.times in clock ticks of 10 ms)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
r, p = [], []
for _ in range(5 * runs):
    r.append(cpu(cli))
    p.append(cpu(numpy))
mr, mp = statistics.median(r), statistics.median(p)
print(f"whole process (CPU, user + system; median of {len(r)} interleaved): tlp-surge response --harmonics 13 {mr * 1e3:.1f} ms, python frc_numpy.py --frc-once {mp * 1e3:.0f} ms; ratio {mp / mr:.0f}x")
PY
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
