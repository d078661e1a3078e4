#!/usr/bin/env bash
# End-to-end checks of the `soildem` command line (what a user sees): outputs, files, refusals.
#   scripts/cli_smoke.sh [path/to/soildem]
set -uo pipefail
soildem="${1:-build/soildem}"
tmp="$(mktemp -d -t soildem-cli.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0

check() {  # check NAME COMMAND...: passes when the command succeeds
  local name="$1"; shift
  if "$@" >"$tmp/out" 2>"$tmp/err"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "cli_smoke: FAIL $name" >&2
    sed 's/^/  | /' "$tmp/out" "$tmp/err" >&2
  fi
}
refused() {  # refused PATTERN ARGS...: soildem exits non-zero, stdout empty, one stderr line matching PATTERN
  local pattern="$1"; shift
  ! "$soildem" "$@" >"$tmp/r_out" 2>"$tmp/r_err" && [[ ! -s "$tmp/r_out" ]] &&
    [[ $(wc -l <"$tmp/r_err") -eq 1 ]] && grep -q -- "$pattern" "$tmp/r_err"
}
in_range() { awk -v x="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(x >= lo && x <= hi) }'; }
json_value() { sed -n "s/^ *\"$1\": *\([^,]*\),\{0,1\}$/\1/p" "$2"; }

check "laws lists 17 combinations" bash -c "'$soildem' laws | sed -n '/^combinations (/,/^combinations the seed/p' | grep -cE '^  [123]\.[0-9]\.[0-9] ' | grep -qx 17"
check "laws lists 9 beyond Table 2" bash -c "'$soildem' laws | sed -n '/^combinations the seed/,/^compatibility/p' | grep -cE '^  [123]\.[0-9]\.[0-9] ' | grep -qx 9"
check "laws: every Table 1 model implemented" bash -c "! '$soildem' laws | grep -q 'not yet implemented'"
check "laws lists the rules" bash -c "'$soildem' laws | grep -q 'requires the Hertzian normal model'"
check "laws --json" bash -c "'$soildem' laws --json | grep -q '\"3.3.3\"'"

check "collide --json" "$soildem" collide --json
cp "$tmp/out" "$tmp/collide.json"
keys="$(grep -o '^  "[a-z_A-Z]*"' "$tmp/collide.json" | tr -d ' "' | sort | tr '\n' ' ')"
check "collide --json keys" test "$keys" = "contact_time_s max_normal_force_N max_overlap_m rebound_spin_rad_s restitution stuck tangential_restitution "
check "collide HSD restitution = 0.5" in_range "$(json_value restitution "$tmp/collide.json")" 0.49 0.51
check "collide text" bash -c "'$soildem' collide --combo 1.1.1 --wall | grep -q '^stuck  *false'"
check "collide oblique Mindlin-JKR" "$soildem" collide --combo HSD-mindlin-JKR --work-of-adhesion 0.2 --speed 1 --angle 30 --json

echo '{"combo": "2.1.1", "young": 5e6, "restitution": 0.8, "speed": 0.3}' >"$tmp/c.json"
check "collide --config" "$soildem" collide --config "$tmp/c.json" --json
check "HLS restitution from config = 0.8" in_range "$(json_value restitution "$tmp/out")" 0.79 0.81
check "flags override the config" bash -c "'$soildem' collide --config '$tmp/c.json' --restitution 0.3 --json | grep -q '\"restitution\": 0.[23]'"

check "collide --series" "$soildem" collide --series "$tmp/s.csv"
check "series CSV" bash -c "head -1 '$tmp/s.csv' | grep -q '^t_s,overlap_m,normal_force_N' && [[ \$(wc -l <'$tmp/s.csv') -gt 100 ]] && [[ ! -e '$tmp/s.csv.tmp' ]]"

check "refuses LSD-mindlin with the rule" refused "Mindlin-Deresiewicz (mindlin) tangential requires the Hertzian" collide --normal LSD --tangential mindlin
check "refuses LSD-JKR with the rule" refused "Johnson-Kendall-Roberts (JKR) cohesion requires the hysteretic or Hertzian" collide --combo LSD-coulomb-JKR
check "refuses HSD-EEPA with the rule" refused "(EEPA) cohesion requires the hysteretic normal model (HLS)" collide --combo HSD-coulomb-EEPA
check "collide JKR on HLS (2.2.3)" "$soildem" collide --combo 2.2.3 --work-of-adhesion 0.2 --speed 0.5 --json
check "collide EEPA" "$soildem" collide --normal HLS --tangential coulomb --cohesion EEPA --work-of-adhesion 1 --json
check "collide HSCM-adhesion" "$soildem" collide --combo HLS-linear-HSCM-adhesion --adhesion-stiffness-ratio 0.2 --json
check "collide bond breaks" bash -c "'$soildem' collide --combo 3.2.4 --bond-formation-gap 1e-5 --bond-tensile-strength 100 --speed 0.5 --json | grep -q '\"stuck\": false'"
check "force-curve EEPA" "$soildem" force-curve --combo 2.2.5 --work-of-adhesion 1 --out "$tmp/eepa.csv" --png "$tmp/eepa.png"
check "force-curve bond" "$soildem" force-curve --combo 3.2.4 --out "$tmp/bond.csv"
check "force-curve bond pulls, then breaks" bash -c "awk -F, 'NR > 1 && \$8 == 1 && \$5 < 0 { n++ } END { exit !(n > 10 && \$8 == 0) }' '$tmp/bond.csv'"
check "refuses poisson 0.6" refused "poisson" collide --poisson 0.6
check "refuses young -1" refused "young" collide --young -1
check "refuses radius 0" refused "radius" collide --radius 0
check "refuses restitution 1.5" refused "restitution" collide --restitution 1.5
check "refuses an unknown law" refused "unknown cohesion law" collide --cohesion glue
check "refuses an unknown flag" refused "not expected" collide --bogus 1
check "reproduce --resume needs the folder to reuse" refused "--resume needs --out" reproduce --resume
check "refuses an unknown config key" refused "unknown key" collide --config <(echo '{"yung": 1}')

check "force-curve CSV" "$soildem" force-curve --combo HSD-coulomb-JKR --work-of-adhesion 9.5 --out "$tmp/f.csv"
check "force-curve JKR pulls" bash -c "awk -F, 'NR > 1 && \$5 < -0.05 { n++ } END { exit !(n > 10) }' '$tmp/f.csv'"
check "force-curve tangential" "$soildem" force-curve --normal HSD --tangential mindlin --cohesion none --path tangential --out "$tmp/t.csv"
if command -v gnuplot >/dev/null; then
  check "force-curve PNG" "$soildem" force-curve --normal HLS --tangential none --cohesion none --png "$tmp/f.png"
  check "PNG file" bash -c "head -c 4 '$tmp/f.png' | grep -q PNG && [[ ! -e '$tmp/f.png.tmp' ]]"
fi

if "$soildem" diagnose --help >/dev/null 2>&1; then
  printf 'soil,moisture_pct,angle_deg,angle_min_deg,angle_max_deg,clay_pct\ns,10,20,19,21,15\n' > "$tmp/m.csv"
  check "synthesize refuses an unknown effect" refused "unknown candidate effect 'glue'" synthesize --baseline 3.2.1 --hidden glue --strength 1 --conditions "$tmp/m.csv" --out "$tmp/h.csv"
  check "synthesize refuses a strength out of range" refused "strength of rolling_resistance" synthesize --baseline 3.2.1 --hidden rolling_resistance --strength 9 --conditions "$tmp/m.csv" --out "$tmp/h.csv"
  check "synthesize refuses a missing column" refused "missing column 'moisture_pct'" synthesize --baseline 3.2.1 --conditions <(echo 'soil,x') --out "$tmp/h.csv"
  check "diagnose refuses a bad angle range" refused "angle_min_deg <= angle_deg" diagnose --baseline 3.2.1 --measured <(printf 'soil,moisture_pct,angle_deg,angle_min_deg,angle_max_deg\ns,10,20,21,22\n')
  check "diagnose leaves out a condition beyond the test's reach, and refuses too few left" refused "within the test's reach (got 2 of 3; above 42.7 deg" diagnose --baseline 3.2.1 --out "$tmp/dg" --measured <(printf 'soil,moisture_pct,angle_deg,angle_min_deg,angle_max_deg\ns,10,20,19,21\ns,12,22,21,23\nt,14,50,48,52\n')
  check "no half-written synthetic data" test ! -e "$tmp/h.csv"
  check "nothing written for a refused diagnosis" test ! -e "$tmp/dg"
fi

if "$soildem" compare --help >/dev/null 2>&1; then
  check "compare refuses a folder without runs" refused "OLD = '$tmp/none' holds no run results" compare "$tmp/none" "$tmp/none"
fi
mkdir -p "$tmp/foreign/runs"
echo '{"results": {"build": "GNU 99.0.0, Release (-O3), generic x86-64, pair loop avx512"}, "parameters": {}}' >"$tmp/foreign/runs/1.1.1_LSD-linear-constant_seed1.json"
check "sweep --resume refuses a run summary of another build" refused "1.1.1_LSD-linear-constant_seed1.json: build 'GNU 99.0.0.*runs are resumed only by the build that made them" sweep --combos 1.1.1 --seeds 1 --resume --out "$tmp/foreign"
check "repose refuses an unknown fill method" refused "protocol.fill = 'sand' is not a fill method (allowed: pour, layers, lattice)" repose --fill sand --out "$tmp/r.h5"
check "repose refuses a pour rate of 0 by name" refused "protocol.pour_rate = 0" repose --config <(echo '{"protocol": {"pour_rate": 0}}') --out "$tmp/r.h5"
check "repose refuses an energy tolerance of 0 by name" refused "numerics.energy_tolerance = 0" repose --energy-tolerance 0 --out "$tmp/r.h5"
check "repose --check takes --energy" "$soildem" repose --energy --check --json
check "a configuration file sets the energy ledger" bash -c "echo '{\"numerics\": {\"energy_ledger\": true, \"energy_tolerance\": 0.02}}' > '$tmp/e.json' && '$soildem' repose --config '$tmp/e.json' --check --json >/dev/null"
check "no half-written repose output" test ! -e "$tmp/r.h5"
check "collide takes every parameter row as a flag" "$soildem" collide --normal LSD --added-force-fraction 0.5 --added-adhesive-distance 1e-4 --speed 0.01 --json
check "collide refuses an infinite parameter by name" refused "tangential-stiffness-ratio = inf" collide --tangential-stiffness-ratio inf

if "$soildem" sensitivity --help >/dev/null 2>&1; then
  check "sensitivity refuses an odd number of levels" refused "levels = 3 is outside the allowed range an even number" sensitivity --levels 3 --out "$tmp/sens"
  check "sensitivity refuses one trajectory" refused "trajectories = 1" sensitivity --trajectories 1 --out "$tmp/sens"
  check "sensitivity refuses a shard beyond the count" refused "--shard '2/2'" sensitivity --shard 2/2 --out "$tmp/sens"
  check "a refused sensitivity study writes nothing" test ! -e "$tmp/sens"
  check "calibrate refuses a shard beyond the count" refused "--shard '3/2'" calibrate --shard 3/2 --out "$tmp/cal"
  check "a refused calibration writes nothing" test ! -e "$tmp/cal"
fi

if "$soildem" export --help >/dev/null 2>&1; then
  check "export table: every law, 18 rows" bash -c "'$soildem' export table | tail -n +3 | grep -c '^| [a-z]* | ' | grep -qx 18"
  check "export refuses HLS with the rule" refused "HLS (Walton-Braun) has no LAMMPS 29Sep2021 equivalent" export collision --engine lammps --out "$tmp/deck" --normal HLS
  check "export refuses rolling A" refused "rolling A (constant moment) has no pair granular counterpart" export collision --engine lammps --out "$tmp/deck" --rolling A
  check "export refuses the parallel bond" refused "bond cohesion has no pair granular equivalent" export collision --engine lammps --out "$tmp/deck" --combo HSD-linear-bond
  check "export asks for --approximate" refused "pass --approximate to write it" export collision --engine lammps --out "$tmp/deck" --tangential mindlin
  check "export refuses an unknown engine" refused "engine" export collision --engine abaqus --out "$tmp/deck"
  check "export to LIGGGHTS refuses JKR" refused "JKR cohesion has no LIGGGHTS-PUBLIC 3.8 equivalent" export collision --engine liggghts --out "$tmp/deck" --cohesion JKR --work-of-adhesion 0.1
  check "export to LIGGGHTS refuses a spin" refused "spin = 10 rad/s" export collision --engine liggghts --out "$tmp/deck" --tangential none --spin 10
  check "a refused export writes nothing" test ! -e "$tmp/deck"
  check "export collision writes the deck" "$soildem" export collision --engine lammps --out "$tmp/deck" --tangential none --json
  cp "$tmp/out" "$tmp/export.json"
  check "the deck is exact for HSD-none-none" bash -c "grep -q '\"exact\": true' '$tmp/export.json' && grep -q 'hertz/material .* limit_damping' '$tmp/deck/in.lammps' && test -s '$tmp/deck/export.json'"
  check "export collision for LIGGGHTS" bash -c "'$soildem' export collision --engine liggghts --out '$tmp/deck2' --tangential none --json | grep -q '\"exact\": true' && grep -q 'model hertz .* limitForce on' '$tmp/deck2/in.liggghts'"
fi

echo "cli_smoke: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
