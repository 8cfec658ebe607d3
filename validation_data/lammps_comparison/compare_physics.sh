#!/usr/bin/env bash
# The engine against LAMMPS on the scene of case.yaml (issue 4 item 5): run it with
# `segrheo calibrate` and with `segrheo dem export-lammps` + `lmp -in in.segrheo` +
# `segrheo dem analyse-lammps`, then compare phi(y), u(y), P(y), tau(y) and v_L (compare.py).
# Both serial (one core): the engine with --threads 1, lmp as one process with one thread.
#
# usage: compare_physics.sh [SEGRHEO] [WORK]
#   SEGRHEO  the segrheo binary (default: build/apps/segrheo of this checkout)
#   WORK     where the runs go (default: a new temporary directory); the comparison's CSV
#            files, summary.txt and wall times are written next to this script
# About 5 min for the engine and 10 min for LAMMPS on one core of the machine of README.md.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
segrheo=${1:-$here/../../build/apps/segrheo}
work=${2:-$(mktemp -d)}
case_file=$here/case.yaml
command -v lmp > /dev/null || { echo "compare_physics.sh: lmp is not on PATH" >&2; exit 1; }
mkdir -p "$work"

echo "engine: segrheo calibrate (serial)"
/usr/bin/time -f "%e s wall, %U s user" -o "$work/engine.time" \
  "$segrheo" calibrate "$case_file" --out "$work/engine" --threads 1 --restart > "$work/engine.log"

echo "LAMMPS: export, lmp -in in.segrheo (serial), analyse"
rm -rf "$work/lammps" "$work/lammps_analysis"
"$segrheo" dem export-lammps "$case_file" --out "$work/lammps" > "$work/export.log"
(cd "$work/lammps" && OMP_NUM_THREADS=1 /usr/bin/time -f "%e s wall, %U s user" -o ../lammps.time \
  lmp -in in.segrheo -log log.lammps -screen none)
"$segrheo" dem analyse-lammps "$case_file" "$work/lammps" --out "$work/lammps_analysis" \
  > "$work/analyse.log"

/usr/bin/python3 "$here/compare.py" "$work/engine" "$work/lammps_analysis" "$here"
{
  echo "engine (segrheo calibrate --threads 1): $(cat "$work/engine.time")"
  echo "lammps (lmp, 1 process, 1 thread):      $(cat "$work/lammps.time")"
  grep -m1 "grains" "$work/export.log"
} | tee "$here/wall_times.txt"
# The two codes' calibration files, for the record.
cp "$work/engine/calibration.yaml" "$here/engine_calibration.yaml"
cp "$work/lammps_analysis/calibration.yaml" "$here/lammps_calibration.yaml"
cp "$work/engine/profile.csv" "$here/engine_profile.csv"
cp "$work/lammps_analysis/profile.csv" "$here/lammps_profile.csv"
cp "$work/engine/points.csv" "$here/engine_points.csv"
cp "$work/lammps_analysis/points.csv" "$here/lammps_points.csv"
