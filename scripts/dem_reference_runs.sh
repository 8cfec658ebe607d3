#!/usr/bin/env bash
# Runs the DEM reference runs of validation_data/ that are not finished (mixtures, intruders), one
# after the other, in the order below: a run with a committed run.incomplete/ (its checkpoint) is resumed,
# one with run/ is skipped. Each is long (1-3 h on two threads, README.md of each folder); stop
# with Ctrl-C or kill at any time: the last checkpoint (every window) is kept, and
#   git add -f validation_data/<scene>/run.incomplete
# commits it so that another machine resumes the run.
#
#   scripts/dem_reference_runs.sh [--threads N] [--segrheo PATH] [SCENE ...]
#
# SCENE: folder names under validation_data/ (default: all of the queue, in its order).
# Progress goes to stderr of each run and to validation_data/<scene>/run.log (not committed).
# On a two-core machine that also builds or tests, use --threads 1: two OpenMP threads slow 10 to
# 20 times (measured: 1-5e6 particle-steps/s instead of 2.4e7) under any second job (most likely
# their barriers spin-waiting); one thread takes half the speed of two on an idle machine and keeps it.
set -euo pipefail
cd "$(dirname "$0")/.."

threads=2
segrheo=build/apps/segrheo
queue=(dem_mixture_fig2b_29deg dem_intruders_r2_steady dem_mixture_fig3a_fT020 dem_mixture_fig3a_fT080
       dem_mixture_fig2a_box20 dem_mixture_fig2a_seed2 dem_mixture_fig3b_r2_f02 dem_mixture_fig2a_seed3
       dem_mixture_fig3b_r2_f08 dem_mixture_fig2b_23deg dem_mixture_fig3a_fT020_presegregated
       dem_intruders_r15_theta29 dem_mixture_ternary dem_intruders_r15_steady
       dem_mixture_ternary_small_near_base dem_mixture_density_r1 dem_intruders_r133)
scenes=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --threads) threads="$2"; shift 2 ;;
    --segrheo) segrheo="$2"; shift 2 ;;
    -h|--help) sed -n 2,15p "$0"; exit 0 ;;
    *) scenes+=("$1"); shift ;;
  esac
done
[[ ${#scenes[@]} -gt 0 ]] || scenes=("${queue[@]}")
[[ -x "$segrheo" ]] || { echo "dem_reference_runs: no $segrheo (build first)" >&2; exit 1; }

for s in "${scenes[@]}"; do
  d=validation_data/$s
  [[ -f $d/case.yaml ]] || { echo "dem_reference_runs: no $d/case.yaml" >&2; exit 1; }
  if [[ -d $d/run ]]; then
    echo "$s: finished (skipped)"
    continue
  fi
  resume=()
  [[ -d $d/run.incomplete ]] && resume=(--resume)
  echo "$s: ${resume[*]:-start} on $threads thread(s), $(date -u +%FT%TZ)"
  "$segrheo" calibrate "$d/case.yaml" --out "$d/run" --threads "$threads" "${resume[@]}" \
    2> >(tee "$d/run.log" >&2)
  echo "$s: done $(date -u +%FT%TZ)"
done
