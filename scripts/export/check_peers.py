#!/usr/bin/env python3
"""soildem against LAMMPS (or LIGGGHTS, --engine liggghts) on the decks `soildem export` writes: two-body collisions for every mapped law, and
the lifted-cylinder test on soildem's own packings over several seeds, each in LAMMPS on one rank and on two
(mpirun -np 2).

Collisions (R = 2.5 mm, rho = 2650, E = 1.4 MPa, nu = 0.35, dt = 1e-6 s, 1000+ steps a contact): soildem's
figures come from its own run of the same case (export.json "soildem"); LAMMPS's from series.txt: the contact
time = steps with a non-zero force on body 1 x dt (soildem counts the same), the restitution = -(normal relative
speed after) / before, the tangential restitution and the rebound spin likewise. An exact mapping must agree to
TOL_EXACT (0.5 %, the integrators are the same velocity Verlet; what is left is the last step of a contact);
an approximate one is measured and reported (its difference is what the README's table states).

Repose (--repose SEEDS): `soildem repose` per seed, its settled fill exported (--packing) and run by LAMMPS;
the heap height H as soildem measures it (scripts/bench/peers/heap_height.py). Agreement: |mean H_lammps -
mean H_soildem| <= 2 sqrt(s1^2/n + s2^2/n) (the seeds' spread), for one rank and for two.

usage: check_peers.py [--engine lammps|liggghts] [--quick] [--repose N [--config F.json] [--model NAME]] [--out DIR] [--json] [--soildem BIN]
  --config  the repose case (default scripts/export/repose_hsd_linear.json, the closest to exact: HSD-linear-none,
            one friction coefficient); scripts/bench/peers/protocol_soildem.json is HSD-mindlin-none + rolling C
  --quick   the ctest subset: the exact collisions, one approximate, one two-rank run (~15 s)
exit: 0 agreement, 1 a disagreement, 77 the engine (lmp, liggghts) absent.
The export's own verdict (export.json "exact") must be the one listed per engine below, and a refusal must be one.
"""
import argparse
import json
import math
import os
import shutil
import statistics
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
TOL_EXACT = 0.005

# (name, what the export must call it in LAMMPS and in LIGGGHTS, collide flags); every case at dt = 1e-6 s
E, A, R = "exact", "approximate", "refused"
COLLISIONS = [
    ("LSD head-on 0.5 m/s", (E, E), "--normal LSD --tangential none --speed 0.5"),
    ("LSD clipped head-on", (E, E), "--normal LSD --tangential none --lsd-clip-tension --speed 0.5"),
    ("LSD-linear clipped oblique 30 deg, wall", (E, A),
     "--normal LSD --tangential linear --lsd-clip-tension --friction-static 0.3 --friction-dynamic 0.3 --wall --speed 0.5 --angle 30"),
    ("LSD-linear clipped oblique 30 deg, sphere", (A, A),
     "--normal LSD --tangential linear --lsd-clip-tension --friction-static 0.3 --friction-dynamic 0.3 --speed 0.5 --angle 30"),
    ("LSD-linear unclipped oblique 30 deg, sphere", (A, A),
     "--normal LSD --tangential linear --friction-static 0.3 --friction-dynamic 0.3 --speed 0.5 --angle 30"),
    ("HSD head-on 0.05 m/s", (E, E), "--normal HSD --tangential none --speed 0.05"),
    ("HSD head-on 0.5 m/s", (E, E), "--normal HSD --tangential none --speed 0.5"),
    ("HSD head-on 2 m/s", (E, E), "--normal HSD --tangential none --speed 2"),
    ("HSD on a rigid wall", (E, E), "--normal HSD --tangential none --wall --speed 0.5"),
    ("HSD-linear oblique 60 deg, wall (sliding)", (E, A),
     "--normal HSD --tangential linear --friction-static 0.3 --friction-dynamic 0.3 --wall --speed 0.5 --angle 60"),
    ("HSD-linear oblique 20 deg, wall (sticking)", (E, A),
     "--normal HSD --tangential linear --friction-static 0.5 --friction-dynamic 0.5 --wall --speed 0.5 --angle 20"),
    ("HSD-mindlin oblique 60 deg, wall (sliding)", (A, A),
     "--normal HSD --tangential mindlin --friction-static 0.3 --friction-dynamic 0.3 --wall --speed 0.5 --angle 60"),
    ("HSD-mindlin oblique 20 deg, wall (sticking)", (A, A),
     "--normal HSD --tangential mindlin --friction-static 0.5 --friction-dynamic 0.5 --wall --speed 0.5 --angle 20"),
    ("HSD-coulomb oblique 60 deg, wall", (A, A),
     "--normal HSD --tangential coulomb --friction-static 0.3 --friction-dynamic 0.3 --wall --speed 0.5 --angle 60"),
    ("HSD-JKR head-on 0.5 m/s, w = 0.1 J/m^2", (A, R),
     "--normal HSD --tangential none --cohesion JKR --work-of-adhesion 0.1 --speed 0.5"),
    ("HSD-constant head-on 0.5 m/s, f_c = 0.5", (A, R),
     "--normal HSD --tangential none --cohesion constant --force-fraction 0.5 --speed 0.5"),
]
QUICK = {"LSD head-on 0.5 m/s", "LSD-linear clipped oblique 30 deg, wall", "HSD head-on 0.5 m/s", "HSD on a rigid wall",
         "HSD-linear oblique 60 deg, wall (sliding)", "HSD-JKR head-on 0.5 m/s, w = 0.1 J/m^2"}
TWO_RANKS = {"HSD head-on 0.5 m/s", "HSD-linear oblique 60 deg, wall (sliding)"}
ENGINES = {"lammps": ("lmp", "in.lammps", 0), "liggghts": ("liggghts", "in.liggghts", 1)}


def run(cmd, cwd=None, env=None):
    p = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"check_peers: {' '.join(cmd)} failed ({p.returncode}):\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    return p.stdout


def peer(engine, folder, ranks):
    exe, deck, _ = ENGINES[engine]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    cmd = [exe, "-in", deck, "-log", "log." + engine]  # (LIGGGHTS 3.8 crashes with -screen none: its output is captured)
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks)] + cmd
    run(cmd, cwd=folder, env=env)


def collision_figures(folder, meta):
    rows = [list(map(float, l.split())) for l in open(os.path.join(folder, "series.txt")) if not l.startswith("#")]
    dt = meta["dt_s"]
    wall = meta["wall"]
    force_steps = sum(1 for r in rows if r[1] != 0 or r[2] != 0)
    v1 = rows[-1]
    vn0, vt0 = meta["v_normal_m_s"], meta["v_tangential_m_s"]  # LIGGGHTS prints from step 1, LAMMPS from step 0
    vn1 = v1[3] - (0 if wall else v1[5])
    vt1 = v1[4] - (0 if wall else v1[6])
    return {"contact_time_s": force_steps * dt, "restitution": -vn1 / vn0,
            "tangential_restitution": vt1 / vt0 if vt0 else 0.0,
            "rebound_spin_rad_s": -v1[7]}  # soildem: spin about t x n = y x x = -z


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def check_collisions(soildem, out, quick, engine):
    results, ok = [], True
    for name, expected, flags in COLLISIONS:
        mapping = expected[ENGINES[engine][2]]
        if quick and name not in QUICK:
            continue
        folder = os.path.join(out, "collision", name.replace(" ", "_").replace("/", "").replace(",", "").replace("=", ""))
        shutil.rmtree(folder, ignore_errors=True)
        p = subprocess.run([soildem, "export", "collision", "--engine", engine, "--out", folder, "--dt", "1e-6", "--approximate"]
                           + flags.split(), capture_output=True, text=True)
        if p.returncode != 0 or mapping == R:  # a refusal must be one line, exit 2, and expected
            passed = mapping == R and p.returncode == 2 and not os.path.exists(folder)
            ok = ok and passed
            results.append({"case": name, "mapping": mapping, "refused": p.stderr.strip(), "passed": passed})
            continue
        meta = json.load(open(os.path.join(folder, "export.json")))
        for ranks in ([1, 2] if name in TWO_RANKS else [1]):
            peer(engine, folder, ranks)
            got = collision_figures(folder, meta)
            want = meta["soildem"]
            keys = ["contact_time_s", "restitution"] + (["tangential_restitution", "rebound_spin_rad_s"]
                                                        if "oblique" in name else [])
            diff = {k: rel(got[k], want[k]) for k in keys}
            passed = mapping != "exact" or all(d <= TOL_EXACT for d in diff.values())
            ok = ok and passed
            results.append({"case": name, "mapping": mapping, "ranks": ranks, "exact_in_export": meta["exact"],
                            "soildem": {k: want[k] for k in keys}, "peer": got,
                            "relative_difference": diff, "tolerance": TOL_EXACT if mapping == "exact" else None,
                            "passed": passed})
            if (mapping == E) != meta["exact"]:
                ok = False
                results[-1]["passed"] = False
                results[-1]["why"] = ("export called this case " + ("exact" if meta["exact"] else "approximate: " +
                                      "; ".join(meta["differences"])))
    return results, ok


def check_repose(soildem, out, seeds, model, config, engine):
    runs = []
    for seed in range(1, seeds + 1):
        folder = os.path.join(out, "repose", f"seed{seed}")
        os.makedirs(folder, exist_ok=True)
        h5 = os.path.join(folder, "soildem.h5")
        combo = ["--combo", model] if model else []
        fig = json.loads(run([soildem, "repose", "--config", config, "--seed", str(seed), "--out", h5,
                              "--no-png", "--json", "--quiet"] + combo))
        run([soildem, "export", "repose", "--engine", engine, "--config", config, "--packing", h5,
             "--out", folder, "--approximate"] + combo)
        meta = json.load(open(os.path.join(folder, "export.json")))
        model = meta["model"]
        row = {"seed": seed, "soildem_H_m": fig["heap_height_m"], "particles": meta["particles"],
               "soildem_particles_on_base": fig["particles_on_base"]}
        for ranks in (1, 2):
            peer(engine, folder, ranks)
            h = json.loads(run([sys.executable, os.path.join(root, "scripts/bench/peers/heap_height.py"),
                                os.path.join(folder, "final.dump"), "--base-diameter", str(meta["base_diameter_m"])]))
            row[f"peer_{ranks}rank_H_m"] = h["heap_height_m"]
            row[f"peer_{ranks}rank_particles_on_base"] = h["particles"]
        runs.append(row)
        print(f"  seed {seed}: soildem H {row['soildem_H_m']*1e3:.2f} mm, {engine} {row['peer_1rank_H_m']*1e3:.2f} mm "
              f"(1 rank) {row['peer_2rank_H_m']*1e3:.2f} mm (2 ranks)", file=sys.stderr)
    n = len(runs)
    summary = {"model": model, "config": os.path.relpath(config, root), "seeds": n, "runs": runs,
               "differences": meta["differences"]}
    ok = True
    s = [r["soildem_H_m"] for r in runs]
    summary["soildem_H_mean_m"] = statistics.mean(s)
    summary["soildem_H_sd_m"] = statistics.stdev(s) if n > 1 else 0.0
    for ranks in (1, 2):
        l = [r[f"peer_{ranks}rank_H_m"] for r in runs]
        sd = statistics.stdev(l) if n > 1 else 0.0
        bound = 2 * math.sqrt((summary["soildem_H_sd_m"] ** 2 + sd ** 2) / n)
        d = statistics.mean(l) - summary["soildem_H_mean_m"]
        summary[f"peer_{ranks}rank"] = {"H_mean_m": statistics.mean(l), "H_sd_m": sd, "difference_m": d,
                                          "bound_2se_m": bound, "passed": abs(d) <= bound}
        ok = ok and abs(d) <= bound
    return summary, ok


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repose", type=int, default=0, metavar="SEEDS")
    ap.add_argument("--model", default=None, help="the combination (default: the --config file's)")
    ap.add_argument("--config", default=os.path.join(here, "repose_hsd_linear.json"))
    ap.add_argument("--out", default=os.path.join(root, "scripts/export/results"))
    ap.add_argument("--soildem", default=os.path.join(root, "build/soildem"))
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--engine", choices=sorted(ENGINES), default="lammps")
    a = ap.parse_args()
    exe = ENGINES[a.engine][0]
    if shutil.which(exe) is None:
        print(f"check_peers: {a.engine} ({exe}) is not installed: skipped (Debian: apt-get install {a.engine})", file=sys.stderr)
        sys.exit(77)
    os.makedirs(a.out, exist_ok=True)
    version = subprocess.run([exe, "-h"], capture_output=True, text=True, cwd=a.out).stdout.splitlines()
    report = {"engine": a.engine, "version": next((l.strip() for l in version if "LAMMPS" in l or "LIGGGHTS" in l), "?")}
    report["collisions"], ok = check_collisions(a.soildem, a.out, a.quick, a.engine)
    if a.repose > 0:
        report["repose"], ok_r = check_repose(a.soildem, a.out, a.repose, a.model, a.config, a.engine)
        ok = ok and ok_r
    report["passed"] = ok
    tmp = os.path.join(a.out, "check.json.tmp")
    with open(tmp, "w") as f:
        json.dump(report, f, indent=2)
    os.replace(tmp, os.path.join(a.out, "check.json"))
    if a.json:
        print(json.dumps(report, indent=2))
    else:
        print(f"{a.engine}: {report['version']}")
        print(f"{'case':46s} {'map':6s} {'ranks':5s} {'t_c soildem':>12s} {'t_c peer':>12s} {'eps soildem':>11s} "
              f"{'eps peer':>10s} {'e_t soildem':>11s} {'e_t peer':>10s}  ok")
        for r in report["collisions"]:
            if "refused" in r:
                print(f"{r['case']:46s} {'refused':6s} {'':5s} {r['refused'][:90]}  {'yes' if r['passed'] else 'NO'}")
                continue
            s, l = r["soildem"], r["peer"]
            et = (f"{s['tangential_restitution']:11.4f} {l['tangential_restitution']:10.4f}"
                  if "tangential_restitution" in s else f"{'':11s} {'':10s}")
            print(f"{r['case']:46s} {r['mapping'][:6]:6s} {r['ranks']:5d} {s['contact_time_s']*1e3:9.4f} ms {l['contact_time_s']*1e3:9.4f} ms "
                  f"{s['restitution']:11.4f} {l['restitution']:10.4f} {et}  {'yes' if r['passed'] else 'NO'}")
        if "repose" in report:
            rp = report["repose"]
            print(f"repose {rp['model']}, {rp['seeds']} seeds: soildem H {rp['soildem_H_mean_m']*1e3:.2f} ± "
                  f"{rp['soildem_H_sd_m']*1e3:.2f} mm")
            for ranks in (1, 2):
                x = rp[f"peer_{ranks}rank"]
                print(f"  {a.engine} {ranks} rank(s): H {x['H_mean_m']*1e3:.2f} ± {x['H_sd_m']*1e3:.2f} mm, difference "
                      f"{x['difference_m']*1e3:+.2f} mm, bound {x['bound_2se_m']*1e3:.2f} mm: {'yes' if x['passed'] else 'NO'}")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
