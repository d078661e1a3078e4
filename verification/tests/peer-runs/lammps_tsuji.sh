#!/usr/bin/env bash
# Runs in.lammps_hertz_tsuji with LAMMPS (Debian bookworm's `lmp`, 29 Sep 2021 update 2; apt-get install lammps)
# for nine damping inputs at 0.5 m/s and input 0.5 at four more speeds. Writes
#   lammps_hertz_tsuji_e0.5.csv   the series of input 0.5 at 0.5 m/s (every 5th step: t_s, overlap_m, fn_N, vrel_mps)
#   lammps_tsuji_summary.csv      one row per run: restitution returned = final relative speed / approach speed;
#                                 contact time = samples with a non-zero force x 5 us (5 us resolution); peaks.
# Usage: bash verification/tests/peer-runs/lammps_tsuji.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
summary="$tmp/summary.csv"
echo "damping_input,speed_mps,restitution_returned,contact_time_s,max_overlap_m,max_force_N,min_force_N" > "$summary"
run() {  # damping input, speed, output series
  local e=$1 v=$2 out=$3 steps
  steps=$(awk -v v="$v" 'BEGIN { printf "%d", 1e-4 / v / 1e-6 + 4000 }')  # the approach, then 4 ms
  lmp -in in.lammps_hertz_tsuji -log none -screen none -var e "$e" -var v "$v" -var out "$out" -var steps "$steps"
  awk -F, -v e="$e" -v v="$v" 'NR > 1 { if ($3 != 0) { n++; if ($2 > smax) smax = $2; if ($3 > fmax) fmax = $3; if ($3 < fmin) fmin = $3 }; last = $4 }
       END { printf "%s,%s,%.9g,%.9g,%.9g,%.9g,%.9g\n", e, v, last / v, n * 5e-6, smax, fmax, fmin }' "$out" >> "$summary"
}
for e in 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9; do
  if [[ $e == 0.5 ]]; then run "$e" 0.5 "$tmp/series.csv"; else run "$e" 0.5 "$tmp/run.csv"; fi
done
for v in 0.05 0.2 1 2; do run 0.5 "$v" "$tmp/run.csv"; done
mv "$tmp/series.csv" lammps_hertz_tsuji_e0.5.csv
mv "$summary" lammps_tsuji_summary.csv
