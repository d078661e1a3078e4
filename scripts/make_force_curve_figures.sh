#!/usr/bin/env bash
# Regenerates the force-curve figures in paper/figures/ with `soildem force-curve` (Table 3 material:
# E 1.4 MPa, nu 0.35, d 5 mm, density 2650, mu_s 0.75, mu_d 0.25, eps 0.5; two equal spheres).
# Usage: scripts/make_force_curve_figures.sh [path/to/soildem]   (default: build/soildem)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
soildem="${1:-$root/build/soildem}"
out="$root/paper/figures"
mkdir -p "$out"
[[ -x "$soildem" ]] || { echo "make_force_curve_figures: no soildem executable at $soildem (run scripts/setup.sh)" >&2; exit 1; }

# HLS (Walton-Braun): load on K1, unload on K2 = K1/eps^2 to 60 % of the peak (past the zero-force point), reload, pull apart.
"$soildem" force-curve --normal HLS --tangential none --cohesion none --max-overlap 1e-4 --unload-to 0.6 \
  --png "$out/force_curve_hls.png"

# JKR (HSD-coulomb-JKR, Table 3 work of adhesion 9.5 J/m^2): snap-in at s = 0, pull-off 1.5 pi w R*,
# neck broken at s_f < 0; quasi-static so the Hertz dashpot does not show.
"$soildem" force-curve --combo HSD-coulomb-JKR --work-of-adhesion 9.5 --max-overlap 2e-4 --unload-to 0.5 \
  --png "$out/force_curve_jkr.png"

# JKR on HLS (2.2.3, Table 1 only): the Walton-Braun loop with JKR's snap-in, neck and pull-off laid on it.
"$soildem" force-curve --combo 2.2.3 --work-of-adhesion 9.5 --max-overlap 4e-5 --unload-to 0.5 \
  --png "$out/force_curve_jkr_hls.png"

# EEPA (2.2.5; n = X = 3/2, lambda_p from eps = 0.5, Table 3's w = 9.5 J/m^2 as Morrissey's surface energy):
# Hertzian loading, the k2 unloading line, the adhesive branch whose pull-off grows with the plastic area.
"$soildem" force-curve --combo 2.2.5 --work-of-adhesion 9.5 --max-overlap 2e-4 --unload-to 0.4 \
  --png "$out/force_curve_eepa.png"

# HSCM-adhesion (2.2.6; Luding's -kc s branch, kc = 0.3 K1, constant K2 = K1/eps^2).
"$soildem" force-curve --combo 2.2.6 --adhesion-stiffness-ratio 0.3 --max-overlap 2e-4 --unload-to 0.4 \
  --png "$out/force_curve_hscm_adhesion.png"

# Parallel bond (3.2.4, HSD with a bond of the defaults: k_n = E/(R1 + R2), sigma_c = tau_c = 10 kPa): formed at
# touching, it adds k_n A s to Hertz while compressed and holds the pair in tension until -F_n/A = sigma_c.
"$soildem" force-curve --combo 3.2.4 --max-overlap 1e-4 --unload-to 0.5 --png "$out/force_curve_bond.png"

# LSD with linear cohesion (k_a 0.2, delta_a 50 um), driven at 0.1 m/s so the dashpot's loop shows.
"$soildem" force-curve --normal LSD --tangential none --cohesion linear --stiffness-fraction 0.2 \
  --adhesive-distance 5e-5 --max-overlap 1e-4 --unload-to 0.5 --speed 0.1 \
  --png "$out/force_curve_lsd_linear.png"

# Mindlin-Deresiewicz tangential path at a held overlap of 100 um: forward beyond the slip limit, back, forward.
"$soildem" force-curve --normal HSD --tangential mindlin --cohesion none --path tangential --max-overlap 1e-4 \
  --max-tangential 1.2e-4 --png "$out/force_curve_mindlin.png"
# ... and within the slip limit (partial slip only).
"$soildem" force-curve --normal HSD --tangential mindlin --cohesion none --path tangential --max-overlap 1e-4 \
  --max-tangential 6e-5 --png "$out/force_curve_mindlin_partial.png"

ls -l "$out"/force_curve_*.png
