#!/usr/bin/env python3
"""The table of scripts/bench/protocol_benchmark.sh from its raw records: RAW/runs.jsonl (protocol_record.py,
one line per timed run) and RAW/meta.json (machine, commits, binaries, versions, the case).
Writes MD (Markdown) and RAW/table.json (the same figures), prints the Markdown, or with --json the JSON.

usage: protocol_report.py RAW MD [--json]
"""
import json
import os
import statistics
import sys

raw, md_path = sys.argv[1], sys.argv[2]
as_json = "--json" in sys.argv[3:]
meta = json.load(open(os.path.join(raw, "meta.json")))
runs = [json.loads(l) for l in open(os.path.join(raw, "runs.jsonl")) if l.strip()]
codes = []
for r in runs:
    if r["code"] not in codes:
        codes.append(r["code"])


def med(code, key):
    v = [r[key] for r in runs if r["code"] == code and r.get(key) is not None]
    return statistics.median(v) if v else None


def span(code, key):
    v = [r[key] for r in runs if r["code"] == code and r.get(key) is not None]
    return (min(v), max(v)) if v else (None, None)


rows = []
for c in codes:
    rs = [r for r in runs if r["code"] == c]
    row = {
        "code": c, "runs": len(rs), "particles": rs[0]["particles"],
        "particles_end": med(c, "particles_on_base") if c.startswith("soildem") else med(c, "particles_end"),
        "lift_steps": med(c, "lift_steps") if not c.startswith("soildem") else round(med(c, "lift_time_s") / rs[0]["dt_s"]),
        "settle_steps": med(c, "settle_steps") if not c.startswith("soildem") else round(med(c, "final_settle_time_s") / rs[0]["dt_s"]),
        "lift_settle_steps": med(c, "lift_settle_steps"),
        "lift_settle_particle_steps": med(c, "lift_settle_particle_steps"),
        "lift_settle_wall_s": med(c, "lift_settle_wall_s"), "lift_settle_wall_s_range": span(c, "lift_settle_wall_s"),
        "particle_steps_per_s": med(c, "lift_settle_particle_steps_per_s"),
        "particle_steps_per_s_range": span(c, "lift_settle_particle_steps_per_s"),
        "particle_steps_per_cpu_s": med(c, "lift_settle_particle_steps_per_cpu_s"),
        "angle_height_deg": [r["angle_height_deg"] for r in rs],
        "heap_height_m": [r["heap_height_m"] for r in rs],
        "rss_mb": med(c, "rss_mb"),
    }
    if c.startswith("soildem"):
        row.update({"fill_wall_s": med(c, "fill_wall_s"), "fill_wall_s_range": span(c, "fill_wall_s"),
                    "fill_particle_steps_per_s": statistics.median(r["fill_particle_steps"] / r["fill_wall_s"] for r in rs),
                    "fill_simulated_s": rs[0]["fill_simulated_s"], "fill_steps": rs[0]["fill_steps"],
                    "whole_wall_s": med(c, "whole_wall_s"), "whole_particle_steps_per_s": med(c, "whole_particle_steps_per_s"),
                    "final_settled": rs[0].get("final_settled"), "heap_state": rs[0].get("heap_state")})
    else:
        row.update({"presettle_steps": rs[0]["presettle_steps"], "presettle_wall_s": med(c, "presettle_wall_s")})
    rows.append(row)
by = {r["code"]: r for r in rows}
ratios = []
for s in [c for c in codes if c.startswith("soildem")]:
    for o in [c for c in codes if c != s and not (s == "soildem-baseline" and c == "soildem")]:
        ratios.append({"soildem": s, "against": o,
                       "particle_steps_per_s_ratio": by[s]["particle_steps_per_s"] / by[o]["particle_steps_per_s"],
                       "wall_time_ratio": by[s]["lift_settle_wall_s"] / by[o]["lift_settle_wall_s"],
                       "particle_steps_per_cpu_s_ratio": by[s]["particle_steps_per_cpu_s"] / by[o]["particle_steps_per_cpu_s"]
                       if by[o]["particle_steps_per_cpu_s"] else None})
table = {"meta": meta, "rows": rows, "ratios": ratios}
with open(os.path.join(raw, "table.json"), "w") as f:
    json.dump(table, f, indent=1)


def f2(x, d=2):
    return "" if x is None else f"{x:.{d}f}"


def m(x):
    return "" if x is None else f"{x / 1e6:.2f} M"


L = []
L.append("# Protocol benchmark: the whole lifted-cylinder test, soildem vs its peers, one core")
L.append("")
L.append(f"{meta['date']}, {meta['machine']}, {meta['cores']} cores. soildem {meta['commit']}"
         f"{meta['dirty']}; binary {meta['soildem']} ({meta['soildem_built']}).")
if meta.get("baseline"):
    b = meta["baseline"]
    L.append(f"Baseline: {b['rev']} = {b['commit']}, built {b['built']} with -DSOILDEM_ONLY_MODELS={b['models']}"
             f" ({b['build_note']}), binary {b['binary']}.")
L.append(f"Peers: {meta['peers_versions']}.")
if meta.get("note"):
    L.append("")
    L.append(f"**{meta['note'].rstrip('. ')}.**")
L.append("")
case = meta["case"]
L.append(f"**Case** (the same in every code, but for the differences listed below): soildem's poured fill of {case['particles']} spheres of 5 mm (seed "
         f"{case['seed']}, {case['combo']}, the configuration scripts/bench/peers/protocol_soildem.json), settled, "
         f"in the cylinder 50 mm x 60 mm on the 130 mm base, dt = {case['dt_s']:.6g} s; lift at 0.1 m/s until the "
         f"cylinder's bottom is 5 mm above the heap (soildem's test: soildem and LAMMPS each end their own lift by "
         f"it; LIGGGHTS lifts for soildem's lift time), then the final settle for soildem's final-settle time "
         f"({case['final_settle_time_s']:.4g} s = {case['settle_steps']} steps; soildem ends it by its own steadiness "
         f"test). The peers read the packing at rest and settle it untimed for {case['presettle_s']:g} s first.")
L.append("")
L.append(f"Timed: the lift + the final settle, one core each, {meta['reps']} rounds run interleaved "
         f"({', '.join(codes)}, ...). soildem: its own clocks of the lift and the final settle (lift_wall_time_s + "
         f"final_settle_wall_time_s), or for a binary older than those, wall_time_s of the whole run minus that of "
         f"the same run stopped after its fill; the particle-steps always by that subtraction (--benchmark-steps 1; "
         f"the fill is deterministic, the same packing in both: checked); peers: the "
         f"sum of the lift's and the settle's 'Loop time'. particle-steps = the particles alive summed over the steps "
         f"(soildem's count; the peers' thermo atom counts every 1000 steps, trapezoid). CPU-seconds (less sensitive "
         f"to a shared machine's load, not to a busy hyperthread sibling): soildem the two processes' user + system "
         f"time's difference, LAMMPS each loop's time x its '% CPU use'; LIGGGHTS reports none. On a loaded machine "
         f"a subtracted wall time is the weak point: a burst of load in one of soildem's two runs moves the difference "
         f"(see the min – max and the load table).")
L.append("")
L.append("| code | rounds | particles start → end (median) | lift steps | settle steps | wall time to the angle [s], median (min – max) | particle-steps/s, median (min – max) | particle-steps per CPU-second, median | angle_height [deg] per round | peak RSS [MB] |")
L.append("|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    lo, hi = r["lift_settle_wall_s_range"]
    plo, phi = r["particle_steps_per_s_range"]
    L.append(f"| {r['code']} | {r['runs']} | {r['particles']} → {r['particles_end']:.0f} | {r['lift_steps']:.0f} | "
             f"{r['settle_steps']:.0f} | {f2(r['lift_settle_wall_s'])} ({f2(lo)} – {f2(hi)}) | "
             f"{m(r['particle_steps_per_s'])} ({m(plo)} – {m(phi)}) | {m(r['particle_steps_per_cpu_s']) or 'not reported'} | "
             f"{', '.join(f2(a, 1) for a in r['angle_height_deg'])} | {r['rss_mb']:.0f} |")
L.append("")
L.append("| soildem binary | against | particle-steps/s: soildem ÷ it (> 1: soildem faster) | wall time to the angle: soildem ÷ it | particle-steps per CPU-second: soildem ÷ it |")
L.append("|---|---|---|---|---|")
for q in ratios:
    L.append(f"| {q['soildem']} | {q['against']} | {f2(q['particle_steps_per_s_ratio'])} | {f2(q['wall_time_ratio'])} | "
             f"{f2(q['particle_steps_per_cpu_s_ratio'])} |")
L.append("")
L.append("**The fill** (soildem only; its wall time is not in the figures above):")
L.append("")
L.append("| soildem binary | fill + its two settles, simulated [s] | steps | wall [s], median (min – max) | particle-steps/s | whole run (fill, lift, settle) wall [s] | whole run particle-steps/s |")
L.append("|---|---|---|---|---|---|---|")
for r in rows:
    if r["code"].startswith("soildem"):
        lo, hi = r["fill_wall_s_range"]
        L.append(f"| {r['code']} | {r['fill_simulated_s']:.3f} | {r['fill_steps']} | {f2(r['fill_wall_s'])} ({f2(lo)} – {f2(hi)}) | "
                 f"{m(r['fill_particle_steps_per_s'])} | {f2(r['whole_wall_s'])} | {m(r['whole_particle_steps_per_s'])} |")
L.append("")
L.append(meta["fill_note"])
L.append("")
L.append("**Where the cases differ** (the decks, scripts/bench/peers/*_protocol.in, say it in full):")
L.append("")
for d in meta["differences"]:
    L.append(f"- {d}")
L.append("")
L.append("The angles differ between the codes: the laws differ in the details above, and DEM is chaotic; this "
         "benchmark is about time. Each round's angle is listed: soildem is deterministic (the same seed gives the "
         "same run), and so is a serial peer run of the same deck, so a code's rounds repeat its angle.")
L.append("")
L.append("Load average (1 / 5 / 15 min) before and after each process (soildem: the whole run, then the fill-only run):")
L.append("")
L.append("| round | code | load before → after |")
L.append("|---|---|---|")
for r in runs:
    pairs = [r["loads"][i:i + 2] for i in range(0, len(r["loads"]), 2)]
    L.append(f"| {r['rep']} | {r['code']} | " + "; ".join(" ".join(a) + " → " + " ".join(b) for a, b in pairs) + " |")
text = "\n".join(L) + "\n"
with open(md_path + ".tmp", "w") as f:
    f.write(text)
os.replace(md_path + ".tmp", md_path)
print(json.dumps(table, indent=1) if as_json else text, end="" if not as_json else "\n")
