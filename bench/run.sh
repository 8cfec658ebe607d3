#!/usr/bin/env bash
# Regenerates bench/results/ (not part of CI; a few minutes on 2 cores):
#   1. builds the benchmark programs in build-bench/ (Release, -DSEGRHEO_BUILD_BENCH=ON, tests off),
#   2. waits (up to 10 min) for the 1-minute load average to fall below 1.5, since the timings
#      need an otherwise idle machine (SEGRHEO_BENCH_WAIT=0 skips the wait),
#   3. runs bench_work_precision, bench_methods_work_precision, the scipy peer
#      (bench/peer_scipy.py, with build/python), bench_stability, bench_sweep_overhead and, when Google
#      Benchmark was found,
#      bench_transient (the default case, 15 repetitions, median reported),
#   4. draws the charts with gnuplot bench/plot.gp,
# and prints its wall time. Usage, from anywhere:
#   bench/run.sh [--reps R]      R timed repetitions per work-precision configuration (default 7)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
REPS=7
while [[ $# -gt 0 ]]; do
  case "$1" in
    --reps) REPS="$2"; shift 2 ;;
    *) echo "usage: bench/run.sh [--reps R]" >&2; exit 64 ;;
  esac
done
JOBS="${SEGRHEO_JOBS:-2}"
start=$(date +%s)
log() { printf 'bench/run.sh: %s\n' "$*" >&2; }

scripts/setup.sh --bench  # python3-scipy for the peer
log "building build-bench/"
configure_log="$(mktemp)"
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DSEGRHEO_BUILD_BENCH=ON \
  -DSEGRHEO_BUILD_TESTS=OFF >"$configure_log" 2>&1 || {
  cat "$configure_log" >&2
  rm -f "$configure_log"
  exit 1
}
rm -f "$configure_log"
# Only the benchmark programs and what they link (not the CLI or other modules).
targets=(bench_work_precision bench_methods_work_precision bench_stability bench_steady_stability
         bench_sweep_overhead)
if cmake --build build-bench --target help | grep -c bench_transient >/dev/null; then
  targets+=(bench_transient)
fi
cmake --build build-bench -j"$JOBS" --target "${targets[@]}"

if [[ "${SEGRHEO_BENCH_WAIT:-1}" != 0 ]]; then
  for _ in $(seq 60); do
    load=$(cut -d' ' -f1 /proc/loadavg)
    awk -v l="$load" 'BEGIN { exit !(l < 1.5) }' && break
    log "load average $load >= 1.5: waiting 10 s for a quiet machine"
    sleep 10
  done
fi

mkdir -p bench/results
B=build-bench/bench
log "work precision ($REPS repetitions per configuration)"
"$B/bench_work_precision" --reps "$REPS" | tee bench/results/work_precision.log
log "work precision of the methods"
"$B/bench_methods_work_precision" --reps "$REPS" | tee build-bench/methods.log
if [[ -d build/python ]]; then
  log "peer: scipy solve_ivp on the same model (needs the Python module in build/python)"
  PYTHONPATH=build/python /usr/bin/python3 bench/peer_scipy.py | tee build-bench/peer.log
else
  log "no build/python module (the README's build makes it): the peer is not run"
fi
log "stability"
"$B/bench_stability" | tee build-bench/stability.log
log "steady solver across hard cases"
"$B/bench_steady_stability" | tee build-bench/steady_stability.log
log "sweep overhead (100 closed-form points)"
"$B/bench_sweep_overhead" | tee build-bench/sweep_overhead.log
if [[ -x "$B/bench_transient" ]]; then
  log "Google Benchmark of the default case"
  "$B/bench_transient" --benchmark_repetitions=15 --benchmark_report_aggregates_only=true \
    | tee bench/results/bench_transient.txt
fi
if command -v gnuplot >/dev/null 2>&1; then
  gnuplot bench/plot.gp
  gnuplot bench/plot_methods.gp
  log "wrote bench/results/work_precision.png, work_precision_methods.png, stability_map.png"
else
  log "gnuplot not found: no charts"
fi
log "wall time $(($(date +%s) - start)) s"
