#!/usr/bin/env bash
# Regenerates the figures of the lessons (verification/lessons/figures/*.png) from `soildem` commands, the
# lesson_data helper (the two scenarios no command draws: rolling on a floor, a lasting contact above the stable
# step), the committed LAMMPS peer run and the committed study's runs. Each PNG is written to a temporary file
# and renamed. Needs gnuplot (pngcairo) and python3 (standard library only, to read JSON).
# Usage: scripts/make_lesson_figures.sh [path/to/soildem] [lesson number ...]   (default: build/soildem, all)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
soildem="${1:-$root/build/soildem}"
shift || true
lessons=("$@")
((${#lessons[@]})) || lessons=(1 2 3 4 5 6 7 8)
build="$(cd "$(dirname "$soildem")" && pwd)"
soildem="$build/$(basename "$soildem")"
lesson_data="$build/verification/tests/lesson_data"
out="$root/verification/lessons/figures"
peer="$root/verification/tests/peer-runs"
[[ -x "$soildem" ]] || { echo "make_lesson_figures: no soildem executable at $soildem (run scripts/setup.sh)" >&2; exit 1; }
[[ -x "$lesson_data" ]] || { echo "make_lesson_figures: no $lesson_data (cmake --build build --target lesson_data)" >&2; exit 1; }
command -v gnuplot >/dev/null || { echo "make_lesson_figures: gnuplot is missing (apt-get install gnuplot-nox)" >&2; exit 1; }
export OMP_WAIT_POLICY=passive  # no re-exec of soildem per call
mkdir -p "$out"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# json KEY...: the values of these keys of the JSON object on stdin, space separated
json() { python3 -c 'import json, sys; d = json.load(sys.stdin); print(" ".join(str(d[k]) for k in sys.argv[1:]))' "$@"; }
# plot NAME: runs the gnuplot script on stdin into NAME.png (through NAME.png.tmp)
plot() {
  local png="$out/$1.png"
  { echo "set terminal pngcairo size 1200,520 enhanced font 'DejaVu Sans,11'"
    echo "set output '$png.tmp'"
    cat
    echo "unset output"; } > "$tmp/plot.gp"
  gnuplot "$tmp/plot.gp"
  mv "$png.tmp" "$png"
  echo "make_lesson_figures: $png"
}
want() { local n; for n in "${lessons[@]}"; do [[ $n == "$1" ]] && return 0; done; return 1; }

# The two grains of every lesson but 3: R = 2.5 mm, E = 1.4 MPa, nu = 0.35, rho = 2650 kg/m^3 (soildem's defaults).

if want 1; then  # ---- Hertz against a linear spring: contact time against impact speed
  : > "$tmp/tc.dat"
  for v in 0.01 0.02 0.05 0.1 0.2 0.5 1 2 3; do  # at 5 m/s these soft grains overlap more than half a radius
    h=$("$soildem" collide --normal HSD --tangential none --restitution 1 --speed "$v" --json | json contact_time_s)
    l=$("$soildem" collide --normal LSD --tangential none --restitution 1 --speed "$v" --json | json contact_time_s)
    echo "$v $h $l" >> "$tmp/tc.dat"
  done
  "$soildem" force-curve --normal HSD --tangential none --restitution 1 --max-overlap 2e-4 --out "$tmp/hertz.csv" >/dev/null
  "$soildem" force-curve --normal LSD --tangential none --restitution 1 --max-overlap 2e-4 --out "$tmp/linear.csv" >/dev/null
  plot 01_hertz_vs_linear <<EOF
set multiplot layout 1,2
set datafile separator whitespace
set logscale xy; set grid; set key top right box opaque
set title 'contact time of two grains (soildem collide, eps = 1)'
set xlabel 'impact speed v [m/s]'; set ylabel 'contact time t_c [s]'
ms = (2650*4.0/3*pi*2.5e-3**3)/2; rs = 1.25e-3; es = 1.4e6/(2*(1-0.35**2)); k = 1.4e6*5e-3/2
plot 2.868266*(ms**2/(rs*es**2*x))**0.2 lw 2 lc rgb '#1f77b4' title 'Hertz: 2.868 (m*^2/(R* E*^2 v))^{1/5}', \
     pi*sqrt(ms/k) lw 2 lc rgb '#d62728' title 'linear: {/Symbol p} (m*/K)^{1/2}, K = E d/2', \
     '$tmp/tc.dat' using 1:2 with points pt 7 ps 1.3 lc rgb '#1f77b4' title 'HSD (collide)', \
     '$tmp/tc.dat' using 1:3 with points pt 5 ps 1.3 lc rgb '#d62728' title 'LSD (collide)'
unset logscale
set datafile separator ','
set title 'force against overlap (soildem force-curve, loading)'
set xlabel 'overlap s [um]'; set ylabel 'F_n [mN]'; set key top left
plot '$tmp/hertz.csv' using (\$2*1e6):(strcol(1) eq 'load' && \$2 > 0 ? \$5*1e3 : 1/0) with lines lw 3 lc rgb '#1f77b4' title 'Hertz K s^{3/2}', \
     '$tmp/linear.csv' using (\$2*1e6):(strcol(1) eq 'load' && \$2 > 0 ? \$5*1e3 : 1/0) with lines lw 3 lc rgb '#d62728' title 'linear K s'
unset multiplot
EOF
fi

if want 2; then  # ---- restitution: three loops, and what a damping input returns
  for law in LSD HSD HLS; do
    "$soildem" collide --normal "$law" --tangential none --restitution 0.5 --speed 0.5 --series "$tmp/$law.csv" --series-every 5 >/dev/null
  done
  : > "$tmp/hsd_e.dat"
  for e in 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9; do
    echo "$e,$("$soildem" collide --normal HSD --tangential none --restitution "$e" --speed 0.5 --density 2600 --json | json restitution)" >> "$tmp/hsd_e.dat"
  done
  plot 02_restitution <<EOF
set multiplot layout 1,2
set datafile separator ','
set grid; set key top left box opaque
set title 'one collision at 0.5 m/s, eps = 0.5 (soildem collide --series)'
set key top right
set xlabel 'overlap s [um]'; set ylabel 'F_n [mN]'
set xzeroaxis lt -1
plot '$tmp/LSD.csv' using (\$2*1e6):(\$2 > -1e-7 ? \$3*1e3 : 1/0) with lines lw 3 lc rgb '#d62728' title 'LSD (pulls at the end)', \
     '$tmp/HSD.csv' using (\$2*1e6):(\$2 > -1e-7 ? \$3*1e3 : 1/0) with lines lw 3 lc rgb '#1f77b4' title 'HSD (clipped at 0)', \
     '$tmp/HLS.csv' using (\$2*1e6):(\$2 > -1e-7 ? \$3*1e3 : 1/0) with lines lw 3 lc rgb '#2ca02c' title 'HLS (Walton-Braun): s_0 left'
set title "restitution returned by a Hertz collision, 0.5 m/s\n(LAMMPS pair granular 'damping tsuji' against soildem HSD)"
set xlabel 'damping input (what the code calls a restitution)'; set ylabel 'restitution returned'
set xrange [0:1]; set yrange [0:1]; set key bottom right
set datafile separator ','
plot x with lines dt 2 lc rgb 'gray' title 'returned = input', \
     '$peer/lammps_tsuji_summary.csv' using 1:(\$2 == 0.5 ? \$3 : 1/0) with points pt 7 ps 1.5 lc rgb '#ff7f0e' title 'LAMMPS 2021 damping tsuji (peer run)', \
     '$tmp/hsd_e.dat' using 1:2 with points pt 4 ps 1.5 lw 2 lc rgb '#1f77b4' title 'soildem HSD' noenhanced
unset multiplot
EOF
fi

if want 3; then  # ---- friction: oblique impacts, and a Masing loop
  : > "$tmp/et.dat"
  for th in 2 5 10 15 20 25 30 32.5 35 40 45 50 60 70 80 85; do
    row="$th"
    for t in coulomb linear mindlin; do
      row="$row $("$soildem" collide --normal HSD --tangential "$t" --wall --young2 70e9 --poisson2 0.33 --radius 2.5e-3 \
        --young 380e9 --poisson 0.23 --density 4000 --friction 0.092 --restitution 0.98 --speed 3.9 --angle "$th" --json \
        | json tangential_restitution)"
    done
    echo "$row" >> "$tmp/et.dat"
  done
  "$soildem" force-curve --normal HSD --tangential mindlin --restitution 1 --path tangential --max-overlap 1e-4 \
    --max-tangential 6e-5 --out "$tmp/masing.csv" >/dev/null
  "$soildem" force-curve --normal HSD --tangential mindlin --restitution 1 --path tangential --max-overlap 1e-4 \
    --max-tangential 1.2e-4 --out "$tmp/sliding.csv" >/dev/null
  plot 03_friction <<EOF
set multiplot layout 1,2
set grid; set key bottom right box opaque
set title "oblique impact on a wall (soildem collide --wall)\nChung & Ooi test 4: Al oxide, 3.9 m/s, mu = 0.092, eps = 0.98" noenhanced
set xlabel 'impact angle from the normal [deg]'; set ylabel 'tangential restitution e_t = v_t''/v_t'
set yrange [0.4:1.05]; set xrange [0:90]
ts = atan(3.5*0.092*1.98)*180/pi
set arrow from ts,0.4 to ts,1.05 nohead dt 3 lc rgb 'gray'
set label 'gross sliding above 32.5 deg' at ts+1,1.02
plot (x > ts ? 1 - 0.092*1.98/tan(x*pi/180) : 1/0) with lines lw 2 lc rgb 'black' title '1 - mu(1+e)/tan(theta)', \
     5.0/7 with lines dt 2 lc rgb 'gray' title '5/7 (rolling at the end)', \
     '$tmp/et.dat' using 1:2 with linespoints pt 7 lc rgb '#d62728' title 'coulomb (no spring)', \
     '$tmp/et.dat' using 1:3 with linespoints pt 5 lc rgb '#2ca02c' title 'linear spring', \
     '$tmp/et.dat' using 1:4 with linespoints pt 9 lc rgb '#1f77b4' title 'Mindlin-Deresiewicz'
unset arrow; unset label; set autoscale
set datafile separator ','
set title "Mindlin-Deresiewicz, two grains at a held overlap of 100 um\n(soildem force-curve --path tangential, mu_s 0.75, mu_d 0.25)" noenhanced
set xlabel 'tangential displacement [um]'; set ylabel 'tangential force resisting it [mN]'; set key top left
set xzeroaxis lt -1; set yzeroaxis lt -1
plot '$tmp/sliding.csv' using (\$4*1e6):(strcol(1) ne 'preload' ? -\$6*1e3 : 1/0) with lines lw 1.5 lc rgb '#bbbbbb' title 'amplitude 120 um: slides (mu_d)', \
     '$tmp/masing.csv' using (\$4*1e6):(strcol(1) eq 'forward' ? -\$6*1e3 : 1/0) with lines lw 3 lc rgb '#1f77b4' title 'virgin curve', \
     '$tmp/masing.csv' using (\$4*1e6):(strcol(1) eq 'back' ? -\$6*1e3 : 1/0) with lines lw 3 lc rgb '#d62728' title 'back (Masing: twice the virgin curve)', \
     '$tmp/masing.csv' using (\$4*1e6):(strcol(1) eq 'forward again' ? -\$6*1e3 : 1/0) with lines lw 3 lc rgb '#2ca02c' title 'forward again: the loop closes'
unset multiplot
EOF
fi

if want 4; then  # ---- rolling resistance: rolling to rest, and on a slope
  "$lesson_data" rolling > "$tmp/rolling.csv"
  plot 04_rolling <<EOF
set multiplot layout 1,2
set datafile separator ','
set grid; set key top right box opaque
set title 'a grain launched rolling at 0.1 m/s on a flat floor (mu_r = 0.05)'
set xlabel 'time [s]'; set ylabel 'speed [m/s]'; set yrange [-0.01:0.11]
plot '$tmp/rolling.csv' using 2:(strcol(1) eq 'none' ? \$4 : 1/0) with lines lw 3 lc rgb '#7f7f7f' title 'no rolling resistance: rolls on', \
     '$tmp/rolling.csv' using 2:(strcol(1) eq 'A' ? \$4 : 1/0) with lines lw 3 lc rgb '#d62728' title 'type A (constant moment)', \
     '$tmp/rolling.csv' using 2:(strcol(1) eq 'C' ? \$4 : 1/0) with lines lw 2 dt 2 lc rgb '#1f77b4' title 'type C (elastic-plastic spring)', \
     0.1 - 5.0/7*0.05*9.81*x > 0 ? 0.1 - 5.0/7*0.05*9.81*x : 0 with lines dt 3 lc rgb 'black' title 'v_0 - (5/7) mu_r g t'
set title 'a grain released at rest on a slope'
set xlabel 'time [s]'; set ylabel 'distance down the slope [mm]'; set autoscale; set logscale y; set yrange [1e-4:*]
set key top left
plot '$tmp/rolling.csv' using 2:(strcol(1) eq 'none slope 5 deg' && \$3 > 0 ? \$3*1e3 : 1/0) with lines lw 3 lc rgb '#7f7f7f' title 'smooth sphere, 5 deg: (5/14) g sin(b) t^2', \
     '$tmp/rolling.csv' using 2:(strcol(1) eq 'C slope 10 deg' && \$3 > 0 ? \$3*1e3 : 1/0) with lines lw 3 lc rgb '#d62728' title 'type C, mu_r = 0.1, 10 deg: rolls', \
     '$tmp/rolling.csv' using 2:(strcol(1) eq 'C slope 5 deg' ? abs(\$3)*1e3 + 1e-4 : 1/0) with lines lw 3 lc rgb '#1f77b4' title 'type C, mu_r = 0.1, 5 deg: winds up, then held'
unset multiplot
EOF
fi

if want 4; then  # ... and the repose test with smooth spheres and with rolling resistance (~8 s each)
  ( cd "$tmp" && "$soildem" repose --seed 1 --out smooth.h5 --json > smooth.json \
      && "$soildem" repose --seed 1 --rolling C --rolling-friction 0.3 --out rolling.h5 --json > rolling.json )
  for f in smooth rolling; do
    cp "$tmp/$f.png" "$out/04_heap_$f.png.tmp" && mv "$out/04_heap_$f.png.tmp" "$out/04_heap_$f.png"
    echo "make_lesson_figures: $out/04_heap_$f.png"
  done
fi

if want 5; then  # ---- cohesion: three force curves, and JKR's sticking speed
  "$soildem" force-curve --normal LSD --tangential none --cohesion constant --force-fraction 0.5 --adhesive-distance 1e-5 \
    --restitution 1 --max-overlap 2e-5 --unload-to 0 --out "$tmp/constant.csv" >/dev/null
  "$soildem" force-curve --normal LSD --tangential none --cohesion linear --stiffness-fraction 0.05 --adhesive-distance 1e-5 \
    --restitution 1 --max-overlap 2e-5 --unload-to 0 --out "$tmp/linear.csv" >/dev/null
  "$soildem" force-curve --normal HSD --tangential none --cohesion JKR --work-of-adhesion 0.1 --restitution 1 \
    --max-overlap 2e-5 --unload-to 0 --out "$tmp/jkr.csv" >/dev/null
  : > "$tmp/jkr_v.dat"
  for v in 0.002 0.004 0.006 0.007 0.008 0.009 0.01 0.012 0.015 0.02 0.03 0.04; do
    echo "$v $("$soildem" collide --normal HSD --tangential none --cohesion JKR --work-of-adhesion 0.1 --restitution 1 \
      --speed "$v" --json | json restitution stuck)" >> "$tmp/jkr_v.dat"
  done
  plot 05_cohesion <<EOF
set multiplot layout 1,2
set datafile separator ','
set grid; set key bottom right box opaque
set title 'two grains pressed to 20 um and pulled apart (soildem force-curve)'
set xlabel 'overlap s [um]  (< 0: gap)'; set ylabel 'F_n [mN]'; set xrange [-12:6]; set yrange [-2:1.6]; set key top left
set xzeroaxis lt -1; set yzeroaxis lt -1
plot '$tmp/constant.csv' using (\$2*1e6):(\$5*1e3) with lines lw 3 lc rgb '#2ca02c' title 'LSD + constant (f_c 0.5, {/Symbol d}_a 10 um)', \
     '$tmp/linear.csv' using (\$2*1e6):(\$5*1e3) with lines lw 3 lc rgb '#d62728' title 'LSD + linear (k_a 0.05, {/Symbol d}_a 10 um)', \
     '$tmp/jkr.csv' using (\$2*1e6):(\$5*1e3) with lines lw 3 lc rgb '#1f77b4' title 'JKR, w = 0.1 J/m^2 (the neck: s < 0)', \
     -1.5*pi*0.1*1.25e-3*1e3 with lines dt 2 lc rgb '#1f77b4' title '-F_c = -1.5 {/Symbol p} w R*'
set autoscale; set datafile separator whitespace
set title 'JKR impacts of two grains (w = 0.1 J/m^2, eps = 1; soildem collide)'
set xlabel 'impact speed v [m/s]'; set ylabel "rebound speed v' [m/s]"; set key bottom right
vs = 1.0348*((1.5*pi*0.1*1.25e-3)**5/(((2650*4.0/3*pi*2.5e-3**3)/2)**3*(1.4e6/(2*(1-0.35**2)))**2*1.25e-3))**(1.0/6)
set arrow from vs,0 to vs,0.04 nohead dt 3 lc rgb 'gray'
set label 'V_s' at vs,0.036 offset 0.5,0
plot (x > vs ? sqrt(x**2 - vs**2) : 0) with lines lw 2 lc rgb 'black' title "sqrt(v^2 - V_s^2), 0 below V_s", \
     '$tmp/jkr_v.dat' using 1:(strcol(3) eq "True" ? 0 : \$1*\$2) with points pt 7 ps 1.5 lc rgb '#1f77b4' title 'collide (stuck: 0)'
unset multiplot
EOF
fi

if want 6; then  # ---- liquid bridges: the Willett force, and the Bond number against grain size
  for v in 1e-11 1e-10 1e-9; do
    "$soildem" force-curve --normal HSD --tangential none --restitution 1 --bridge-surface-tension 0.072 --bridge-volume "$v" \
      --max-overlap 2e-5 --unload-to 0 --out "$tmp/bridge_$v.csv" >/dev/null
  done
  : > "$tmp/bond.dat"
  for d in 0.5e-3 1e-3 2e-3 3e-3 4e-3 5e-3 7e-3 10e-3 20e-3; do
    r=$(python3 -c "print($d/2)")
    f=$("$soildem" force-curve --normal HSD --tangential none --restitution 1 --radius "$r" --bridge-surface-tension 0.072 \
        --bridge-volume 1e-12 --max-overlap 1e-6 --unload-to 0 --steps 10 | awk -F, 'NR > 1 && $5 < m { m = $5 } END { print -m }')
    echo "$d $f" >> "$tmp/bond.dat"
  done
  plot 06_liquid_bridges <<EOF
set multiplot layout 1,2
set datafile separator ','
set grid; set key bottom right box opaque
set title 'a water bridge between two grains, pulled apart (soildem force-curve)'
set xlabel 'gap D [mm]'; set ylabel 'bridge force [mN] (attractive)'; set key top right
f0 = 2*pi*2.5e-3*0.072*1e3
willett(D, V) = D < V**(1.0/3) ? f0/(1 + 2.1*(D/2)*sqrt(2.5e-3/V) + 10*((D/2)*sqrt(2.5e-3/V))**2) : 1/0
set samples 500
set xrange [0:1.1]
plot for [k=11:9:-1] '$tmp/bridge_1e-'.k.'.csv' using (-\$2*1e3):(strcol(1) eq 'pull apart' && \$2 < 0 ? -\$5*1e3 : 1/0) with lines lw 3 title 'V = 1e-'.k.' m^3', \
     for [k=11:9:-1] willett(x*1e-3, 10.0**(-k)) with lines dt 2 lc rgb 'black' title (k == 9 ? 'Willett et al. 2000, to s_c = V^{1/3}' : '')
set datafile separator whitespace
set title 'Bond number of a water bridge at contact: F_0 / (m g)'
set autoscale x
set xlabel 'grain diameter d [mm]'; set ylabel 'Bo'; set logscale xy; set key top right
plot 6*0.072/(2650*9.81*(x*1e-3)**2) with lines lw 2 lc rgb 'black' title 'Bo = 6 {/Symbol g} / ({/Symbol r} g d^2)', \
     '$tmp/bond.dat' using (\$1*1e3):(\$2/(2650*pi*\$1**3/6*9.81)) with points pt 7 ps 1.5 lc rgb '#1f77b4' title 'soildem (force-curve)', \
     1 with lines dt 2 lc rgb 'gray' notitle
unset multiplot
EOF
fi

if want 7; then  # ---- time step: a lasting contact above the stable step, and a collision's steps
  "$lesson_data" verlet > "$tmp/verlet.csv"
  tc=$("$soildem" collide --normal HSD --tangential none --restitution 1 --speed 0.5 --json | json contact_time_s)
  : > "$tmp/steps.dat"
  for n in 10 12 15 20 30 50 100 200 500 1000 2000; do
    dt=$(python3 -c "print($tc / $n * (1 - 1e-9))")
    echo "$n $("$soildem" collide --normal HSD --tangential none --restitution 1 --speed 0.5 --dt "$dt" --json | json restitution max_normal_force_N)" >> "$tmp/steps.dat"
  done
  plot 07_time_step <<EOF
set multiplot layout 1,2
set datafile separator ','
set grid; set key top left box opaque
set title "a lasting contact (two grains under a steady load, LSD), velocity Verlet\n(lesson\\\\_data verlet: collide and repose refuse these steps)"
set xlabel 'step'; set ylabel 'vibration energy / initial'; set logscale y; set yrange [0.1:1e16]; set format y '10^{%T}'
plot '$tmp/verlet.csv' using 2:(\$1 == 0.9 ? \$3 : 1/0) with linespoints pt 7 lc rgb '#2ca02c' title 'dt = 0.9 dt_c: bounded', \
     '$tmp/verlet.csv' using 2:(\$1 == 0.99 ? \$3 : 1/0) with linespoints pt 5 lc rgb '#ff7f0e' title 'dt = 0.99 dt_c: bounded', \
     '$tmp/verlet.csv' using 2:(\$1 == 1.1 ? \$3 : 1/0) with linespoints pt 9 lc rgb '#d62728' title 'dt = 1.1 dt_c: x 5.9 per step, until the contact opens'
unset logscale; set autoscale
set datafile separator whitespace
ms = (2650*4.0/3*pi*2.5e-3**3)/2; rs = 1.25e-3; es = 1.4e6/(2*(1-0.35**2))
fmax = 4.0/3*es*sqrt(rs)*((15*ms*0.25/(16*es*sqrt(rs)))**0.4)**1.5
set title 'one Hertz collision at 0.5 m/s, eps = 1 (soildem collide --dt)'
set xlabel 'steps per contact t_c/dt'; set ylabel 'error'; set logscale xy; set key top right
set format y '10^{%T}'
plot '$tmp/steps.dat' using 1:(abs(\$2 - 1)) with linespoints pt 7 ps 1.3 lw 2 lc rgb '#1f77b4' title '|restitution - 1|', \
     '$tmp/steps.dat' using 1:(abs(\$3/fmax - 1)) with linespoints pt 5 ps 1.3 lw 2 lc rgb '#d62728' title '|F_{max} / Hertz F_{max} - 1|'
unset multiplot
EOF
fi

if want 8; then  # ---- the repose test: the study's angles against one particle layer
  python3 - "$root/paper" > "$tmp/angles.dat" <<'PY'
import glob, json, os, sys
rows = {}
for scen, label in (("table3_only", "A"), ("table3_with_choices", "B")):
    for f in sorted(glob.glob(os.path.join(sys.argv[1], scen, "sweep", "runs", "*.json"))):
        d = json.load(open(f)); r = d["results"]
        if r["heap_state"] != "heap": continue
        rows.setdefault((label, d["id"]), []).append(r["angle_height_deg"])
i = 0
for scen in ("A", "B"):
    for (label, cid), v in sorted(rows.items()):
        if label != scen: continue
        for a in v: print(i, label, cid, a)
        i += 1
    i += 2  # a gap between the scenarios
PY
  plot 08_angles <<EOF
set grid ytics; set key top left box opaque
set title "the committed study's heaps (paper/*/sweep/runs): angle by the height arctan(2H/D), every seed, columns left out\ndashed: H of k whole 5 mm layers on D = 130 mm (one layer: 4.4 deg); a monolayer sits on the first line"
set ylabel 'angle by the height [deg]'; set xlabel 'combination (scenario A: no rolling resistance | scenario B: rolling C, mu_r 0.2)'
set yrange [0:30]; set xtics rotate by 90 font ',8'
do for [k=1:6] { set arrow from graph 0, first atan(2*k*5.0/130)*180/pi to graph 1, first atan(2*k*5.0/130)*180/pi nohead dt 2 lc rgb '#999999' }
set label 'k layers: arctan(2 k d / D)' at graph 0.99, first atan(2*6*5.0/130)*180/pi + 0.7 right tc rgb '#777777'
plot '$tmp/angles.dat' using 1:(strcol(2) eq "A" ? \$4 : 1/0):xtic(3) with points pt 7 ps 1.2 lc rgb '#d62728' title 'scenario A', \
     '$tmp/angles.dat' using 1:(strcol(2) eq "B" ? \$4 : 1/0):xtic(3) with points pt 5 ps 1.2 lc rgb '#1f77b4' title 'scenario B'
EOF
fi
ls -l "$out"
