#!/usr/bin/env bash
# DEM throughput, segrheo against LAMMPS; writes bench/results/dem_throughput.csv.
#   1. builds bench_dem_throughput in build-bench/ (Release),
#   2. waits (up to 5 min) for the 1-minute load average to fall below 1.5 (SEGRHEO_BENCH_WAIT=0
#      skips the wait),
#   3. for each scene (10 x 10 and 20 x 20 d_S, depth 20 at rest: ~2,400 and ~9,700 grains):
#      bench_dem_throughput warms the chute up (WARMUP time units, on 2 threads), times STEPS steps
#      REPS times on 1 and 2 OpenMP threads, and writes the warmed-up state as a LAMMPS data file;
#      LAMMPS (lmp, in.chute) then runs the same STEPS steps from that state REPS times on 1 and 2
#      MPI ranks, and its "Loop time" gives the seconds.
# Medians of the repetitions are reported. segrheo is timed under three OpenMP wait policies
# (how idle threads wait at a barrier; the engine's SpinBarrier follows OMP_WAIT_POLICY as
# libgomp does): the default (spin about 1 ms, then sleep), PASSIVE (sleep at once) and ACTIVE
# (spin); the column omp_wait_policy says which. With the default policy
# it is also timed on grains shuffled in memory before the warm-up (bench_dem_throughput
# --scramble 1), as a long sheared run leaves them, once with the engine's spatial sort
# (order scrambled_sorted: sort_every 10, the default) and once without (scrambled_unsorted:
# sort_every 0); the column order says which (lattice: the scene's own order, sorted as well).
# One thread (one rank) is timed pinned to each processor in turn, two unpinned; the column cpu
# says which (the two processors of the shared VM were at times 1.28 times apart in speed).
# Before and after, bench_machine_jitter measures the time the machine takes from each processor
# (the CSV's header says it, with the two-thread ratio that leaves at most).
# Each timed run follows an untimed one of PRERUN steps in the same configuration (threads or
# ranks, pinning; PRERUN for the 10 x 10 scene, a quarter of it for 20 x 20): a run timed right
# after the other configuration is slower than a long run (bench_dem_throughput.cpp).
# Usage: bench/dem_lammps/run.sh [--steps N] [--reps R] [--warmup T] [--prerun N]
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$ROOT"
STEPS=5000
REPS=3
WARMUP=8
PRERUN=10000
while [[ $# -gt 0 ]]; do
  case "$1" in
    --steps) STEPS="$2"; shift 2 ;;
    --reps) REPS="$2"; shift 2 ;;
    --warmup) WARMUP="$2"; shift 2 ;;
    --prerun) PRERUN="$2"; shift 2 ;;
    *) echo "usage: bench/dem_lammps/run.sh [--steps N] [--reps R] [--warmup T] [--prerun N]" >&2
       exit 64 ;;
  esac
done
log() { printf 'dem_lammps/run.sh: %s\n' "$*" >&2; }
BIN=build-bench/bench/bench_dem_throughput
OUT=bench/results/dem_throughput.csv
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT

log "building $BIN"
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DSEGRHEO_BUILD_BENCH=ON \
  -DSEGRHEO_BUILD_TESTS=OFF >"$WORK/configure.log" 2>&1 || { cat "$WORK/configure.log" >&2; exit 1; }
cmake --build build-bench -j2 --target bench_dem_throughput bench_machine_jitter \
  >"$WORK/build.log" 2>&1 || { cat "$WORK/build.log" >&2; exit 1; }
JITTER=build-bench/bench/bench_machine_jitter

load1() { cut -d' ' -f1 /proc/loadavg; }
if [[ "${SEGRHEO_BENCH_WAIT:-1}" != 0 ]]; then
  for _ in $(seq 60); do
    awk -v l="$(load1)" 'BEGIN { exit !(l < 1.5) }' && break
    log "load $(load1), waiting"
    sleep 5
  done
fi
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
# What the machine takes from each processor, before and after (bench/machine_jitter.cpp): two
# threads in lock step lose the gaps of both processors.
log "machine jitter"
"$JITTER" --seconds 2 >"$WORK/jitter_before.csv"

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# The processor ids of this shell's affinity mask, one a line ("0-2,5" gives 0 1 2 5).
allowed_processors() {
  taskset -pc $$ | sed 's/.*: //' | tr ',' '\n' |
    awk -F- '{ if (NF == 2) { for (c = $1; c <= $2; ++c) print c } else print $1 }'
}

rows="$WORK/rows.csv"
: >"$rows"
for scene in "10 10" "20 20"; do
  read -r lx lz <<<"$scene"
  prerun=$((PRERUN * 100 / (lx * lz)))
  data="$WORK/chute_${lx}x${lz}.data"
  for policy in default PASSIVE ACTIVE; do
    log "segrheo, ${lx} x ${lz}, OMP_WAIT_POLICY $policy"
    if [[ "$policy" == default ]]; then unset OMP_WAIT_POLICY; else export OMP_WAIT_POLICY="$policy"; fi
    "$BIN" --lx "$lx" --lz "$lz" --depth 20 --warmup "$WARMUP" --steps "$STEPS" --reps "$REPS" \
      --threads 1,2 --prerun "$prerun" --lammps-data "$data" | sed "s/\$/,$policy,lattice/" |
      tee -a "$rows"
  done
  unset OMP_WAIT_POLICY
  for sort_every in 10 0; do
    order=scrambled_sorted
    [[ "$sort_every" == 0 ]] && order=scrambled_unsorted
    log "segrheo, ${lx} x ${lz}, $order"
    "$BIN" --lx "$lx" --lz "$lz" --depth 20 --warmup "$WARMUP" --steps "$STEPS" --reps "$REPS" \
      --threads 1,2 --prerun "$prerun" --scramble 1 --sort-every "$sort_every" |
      sed "s/\$/,default,$order/" | tee -a "$rows"
  done
  atoms="$(awk '/ atoms$/ { print $1; exit }' "$data")"
  # One rank pinned to each processor this shell may run on, in turn, as segrheo's one thread
  # (bench_dem_throughput --pin-one): the processors of the shared VM need not be equally fast.
  # Two ranks unpinned.
  for slot in $(allowed_processors | sed 's/^/1:/') 2:any; do
    np="${slot%%:*}"
    cpu="${slot#*:}"
    log "LAMMPS, ${lx} x ${lz}, $np rank(s), processor $cpu"
    pin=()
    [[ "$cpu" != any ]] && pin=(taskset -c "$cpu")
    for _ in $(seq "$REPS"); do
      mpirun --allow-run-as-root --bind-to none -np "$np" "${pin[@]}" lmp \
        -in bench/dem_lammps/in.chute -var data "$data" -var steps "$STEPS" -var prerun "$prerun" \
        -log none -echo none \
        -screen "$WORK/screen.txt" >/dev/null 2>&1 || { cat "$WORK/screen.txt" >&2; exit 1; }
      awk '/^Loop time of/ { t = $4 } END { print t }' "$WORK/screen.txt"
    done >"$WORK/loop.txt"
    sec="$(median <"$WORK/loop.txt")"
    awk -v n="$atoms" -v np="$np" -v s="$STEPS" -v t="$sec" -v cpu="$cpu" \
      'BEGIN { printf "lammps,%d,%d,%d,%.4f,%.4g,%s,-,-\n", n, np, s, t, n * s / t, cpu }' |
      tee -a "$rows"
  done
done

log "machine jitter"
"$JITTER" --seconds 2 >"$WORK/jitter_after.csv"
jitter() {  # one comment line per row of bench_machine_jitter's output
  awk -F, -v when="$2" 'NR == 1 { next } $1 == "lockstep_ceiling" {
      printf "#   %s: two threads in lock step can reach about %sx one thread\n", when, $2; next }
    { printf "#   %s, %s, processor %s: %.2f%% of the time lost, %.0f gaps/s over 5 us (median %.1f us)\n",
      when, $1, $2, $8, $4, $7 }' "$1"
}

{
  echo "# DEM throughput: segrheo (OpenMP threads) vs LAMMPS $(lmp -h 2>/dev/null | awk '/^Large-scale/ { sub(/.*Simulator - /, ""); print; exit }') (MPI ranks)"
  echo "# scene: monodisperse chute, bumpy base + depth 20 d_S at rest, theta 25 deg, k_n 2e5, dt 1e-4,"
  echo "#   mu 0.5, gamma_n 51.43 (e_n 0.88), gamma_t gamma_n/2, skin 0.2; warm-up $WARMUP time units by segrheo,"
  echo "#   then both codes run $STEPS steps from the same state; particles include the frozen base"
  echo "# seconds: median of $REPS repetitions (LAMMPS: its Loop time), 1 and 2 threads taking turns"
  echo "#   (one thread: one run on each processor per repetition), each timed run after an untimed one"
  echo "#   of $PRERUN steps (10 x 10; a quarter of it for 20 x 20) in the same configuration"
  echo "# omp_wait_policy: segrheo's OMP_WAIT_POLICY (default: unset, its barrier spins about 1 ms, then sleeps)"
  echo "# command: bench/dem_lammps/run.sh --steps $STEPS --reps $REPS --warmup $WARMUP --prerun $PRERUN"
  echo "# date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
  echo "# source: $(git rev-parse --short HEAD 2>/dev/null || echo unknown) (uncommitted changes may apply)"
  echo "# machine: $(nproc) cores, $(uname -m), $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo)"
  echo "# load average before: $load_before; after: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "# order: segrheo's grains in memory (lattice; scrambled_sorted / scrambled_unsorted: shuffled"
  echo "#   before the warm-up, then sorted every 10 list builds / never; LAMMPS sorts every 1000 steps)"
  echo "# cpu: the processor a one-thread (one-rank) run was pinned to, each in turn within a repetition;"
  echo "#   any: unpinned (two threads or ranks)"
  echo "# machine jitter (bench_machine_jitter: gaps in a thread spinning on each processor, alone and"
  echo "#   together; a lock-step two-thread run loses the gaps of both processors):"
  jitter "$WORK/jitter_before.csv" before
  jitter "$WORK/jitter_after.csv" after
  echo "code,particles,threads_or_ranks,steps,seconds,particle_steps_per_s,cpu,omp_wait_policy,order"
  cat "$rows"
} >"$OUT"
log "wrote $OUT"
cat "$OUT"
