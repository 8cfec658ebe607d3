#!/bin/sh
# How the calibration's m_N and c and their 95% intervals change with the number of cycles
# (trajectories) of a finished `segrheo calibrate` run: the analysis of the first k cycles, for
# k = FIRST..N, by resuming a copy of the run with --cycles k (the records and the last checkpoint
# are in the run directory, so nothing is simulated again).
# Usage: interval_vs_cycles.sh SEGRHEO CASE.yaml RUN_DIR [FIRST] > interval_vs_cycles.csv
set -eu
segrheo=$1 case=$2 run=$3 first=${4:-2}
n=$(ls "$run"/cycles | grep -c '^cycle_[0-9]*\.txt$')
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "# m_N (m_S) and c with 95% intervals from the first k cycles of $run; trajectories = k x intruders"
echo "cycles,trajectories,neutral_mass,neutral_mass_low,neutral_mass_high,drag,drag_low,drag_high"
k=$first
while [ "$k" -le "$n" ]; do
  rm -rf "$work/r" "$work/r.incomplete"
  cp -r "$run" "$work/r.incomplete"
  "$segrheo" calibrate "$case" --out "$work/r" --resume --cycles "$k" > /dev/null
  awk -v k="$k" '
    /^  neutral_mass:/ {m = $2}
    /^  neutral_mass_ci95:/ {gsub(/[\[\],]/, " "); ml = $2; mh = $3}
    /^  drag_coefficient:/ {c = $2}
    /^  drag_coefficient_ci95:/ {gsub(/[\[\],]/, " "); cl = $2; ch = $3}
    /^  trajectories:/ {t = $2}
    END {print k "," t "," m "," ml "," mh "," c "," cl "," ch}' "$work/r/calibration.yaml"
  k=$((k + 1))
done
