#!/usr/bin/env bash
# Runs a DEM mixture reference in LAMMPS, resumably, and reads it back: the check of the embedded
# engine against LAMMPS on a mixture scene (validation_data/lammps_mixture_*/README.md).
#
#   scripts/lammps_reference_run.sh [--np N] [--chunk K] [--segrheo PATH] [--analyse-only] SCENE_DIR
#
# SCENE_DIR holds case.yaml (a DEM mixture case). The LAMMPS run lives in SCENE_DIR/lammps/
# (exported once by `segrheo dem export-lammps`), and is run K windows at a time (default 10) on
# N MPI processes (default 2): after each chunk the windows are analysed into SCENE_DIR/run/
# (SCENE_DIR/run.incomplete/ until the last window) and their grain dumps removed, so that a few
# files keep the whole state between chunks: lammps/restart.segrheo, lammps/windows_done.txt and
# run.incomplete/cycles/. Stop it at any time (Ctrl-C, kill: the windows finished so far are
# analysed before it exits; --analyse-only does the same without running LAMMPS), then commit with
#   git add -f SCENE_DIR/lammps SCENE_DIR/run.incomplete
# and the same command resumes the run on any machine with LAMMPS (apt-get install lammps
# openmpi-bin). When the run is complete, SCENE_DIR/agreement/ compares it with the embedded
# engine's run named in SCENE_DIR/engine_run (segrheo compare ENGINE_RUN SCENE_DIR/run).
set -euo pipefail
cd "$(dirname "$0")/.."

np=2
chunk=10
segrheo=build/apps/segrheo
scene=
analyse_only=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --np) np="$2"; shift 2 ;;
    --chunk) chunk="$2"; shift 2 ;;
    --segrheo) segrheo="$2"; shift 2 ;;
    --analyse-only) analyse_only=1; shift ;;
    -h|--help) sed -n 2,18p "$0"; exit 0 ;;
    *) scene="$1"; shift ;;
  esac
done
[[ -n "$scene" && -f "$scene/case.yaml" ]] || { echo "lammps_reference_run: give SCENE_DIR with case.yaml" >&2; exit 64; }
[[ -x "$segrheo" ]] || { echo "lammps_reference_run: no $segrheo (build first)" >&2; exit 1; }
command -v lmp >/dev/null || { echo "lammps_reference_run: no lmp (apt-get install lammps openmpi-bin)" >&2; exit 1; }
[[ "$chunk" =~ ^[1-9][0-9]*$ ]] || { echo "lammps_reference_run: --chunk must be a positive integer" >&2; exit 64; }

case_file="$scene/case.yaml"
total=$("$segrheo" check "$case_file" | sed -n 's/.* \([0-9][0-9]*\) windows).*/\1/p')
[[ -n "$total" ]] || { echo "lammps_reference_run: $case_file is not a DEM mixture case" >&2; exit 1; }
work="$scene/lammps"
if [[ ! -f "$work/in.segrheo" ]]; then
  "$segrheo" dem export-lammps "$case_file" --out "$work"
fi
mpi=(lmp)
if [[ "$np" -gt 1 ]]; then
  mpi=(mpirun -np "$np" lmp)
  [[ "$(id -u)" == 0 ]] && mpi=(mpirun --allow-run-as-root -np "$np" lmp)
fi

done_windows() { cat "$work/windows_done.txt" 2>/dev/null || echo 0; }
# The finished windows' dumps into run(.incomplete)/cycles, then the dumps removed: only the
# records travel to another machine (the dumps are not committed).
analyse() {
  (( $(done_windows) > 0 )) || return 0
  "$segrheo" dem analyse-lammps "$case_file" "$work" --out "$scene/run"
  local k
  for (( k = 0; k < $(done_windows); k++ )); do rm -f "$work/grains.$k.dump"; done
}
if (( analyse_only )); then
  analyse
  exit 0
fi
# lmp runs in the background and the script waits for it, so that a signal to the script stops
# lmp at once (mpirun passes it on to the ranks) and what it finished is analysed.
lmp_pid=
stopped() {
  trap '' INT TERM
  if [[ -n "$lmp_pid" ]]; then
    kill -TERM "$lmp_pid" 2>/dev/null || true
    wait "$lmp_pid" 2>/dev/null || true  # lmp ends by the signal: not an error here
    # The window lmp was in is rerun from the restart on resuming: its partial dump goes.
    rm -f "$work/grains.$(done_windows).dump"
  fi
  analyse
  echo "$(date -u +%FT%TZ) lammps: stopped after window $(done_windows) of $total" >&2
  exit 130
}
trap stopped INT TERM
while (( $(done_windows) < total )); do
  from=$(done_windows)
  stop=$(( from + chunk - 1 < total - 1 ? from + chunk - 1 : total - 1 ))
  echo "$(date -u +%FT%TZ) lammps: windows $from to $stop of $total on $np process(es)"
  if (( from == 0 )); then
    (cd "$work" && OMP_NUM_THREADS=1 exec "${mpi[@]}" -in in.segrheo -var stop_after "$stop" \
       -log log.lammps -screen none) &
  else
    (cd "$work" && OMP_NUM_THREADS=1 exec "${mpi[@]}" -in in.resume.segrheo -var from "$from" \
       -var stop_after "$stop" -log "log.resume.$from" -screen none) &
  fi
  lmp_pid=$!
  wait "$lmp_pid" || { echo "lammps_reference_run: lmp failed (see $work/log.*)" >&2; exit 1; }
  lmp_pid=
  analyse
done
if [[ -f "$scene/engine_run" ]]; then
  "$segrheo" compare "$(cat "$scene/engine_run")" "$scene/run" --out "$scene/agreement"
fi
echo "$(date -u +%FT%TZ) lammps: done ($total windows)"
