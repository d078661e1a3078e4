#!/usr/bin/env python3
"""One line of scripts/bench/results/protocol/runs.jsonl (protocol_benchmark.sh): the figures of one timed run.

soildem: a whole run (repose --json: fill, lift, final settle) and the same run stopped after its fill
(--benchmark-steps 1: the fill is deterministic, so it costs the same work). The lift + final settle part is
their difference: particle-steps = full - (fill-only - one step of the packing), steps likewise; wall time =
the full run's lift_wall_time_s + final_settle_wall_time_s where the binary reports them, else
wall_time_s(full) - wall_time_s(fill-only) (soildem's own clock of run_repose, which covers the fill's set-up,
the stages and the heap's measurement, not the HDF5 output; the one benchmark step of the fill-only run,
~1 ms, is left in the fill-only time). CPU time: the two processes' user + system time (/usr/bin/time), whose
difference also holds the whole run's HDF5 output (a few ms).

peers (LAMMPS, LIGGGHTS): the log of peers/*_protocol.in (runs: presettle, lift, run 0, final settle): lift +
final settle = the sum of those two runs' Loop times and particle-steps (lammps_log.py); the heap height from
the final dump (heap_height.py). CPU time: each loop's wall time x LAMMPS' "% CPU use" (LIGGGHTS prints none).

usage: protocol_record.py soildem LABEL REP FULL.json FILL.json FULL.time FILL.time LOADS   -> one JSON line
       protocol_record.py peer   LABEL REP LOG DUMP PROC.time LOADS
LOADS: "l1 l5 l15|l1 l5 l15[|...]", the load averages before and after each process.
"""
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))


def gnu_time(path):
    """Elapsed wall, CPU (user + system) and peak RSS of a /usr/bin/time -v file."""
    out = {}
    for line in open(path):
        k, _, v = line.strip().rpartition(": ")
        if k == "Maximum resident set size (kbytes)":
            out["rss_mb"] = int(v) / 1024
        elif k in ("User time (seconds)", "System time (seconds)"):
            out["cpu_s"] = out.get("cpu_s", 0) + float(v)
        elif k.startswith("Elapsed (wall clock) time"):
            parts = [float(x) for x in v.split(":")]
            out["process_wall_s"] = sum(p * 60 ** i for i, p in enumerate(reversed(parts)))
    return out


def loads(text):
    return [s.split() for s in text.split("|")]


kind, label, rep = sys.argv[1], sys.argv[2], int(sys.argv[3])
if kind == "soildem":
    full, fill = json.load(open(sys.argv[4])), json.load(open(sys.argv[5]))
    tf, tb = gnu_time(sys.argv[6]), gnu_time(sys.argv[7])
    n = full["particles_inserted"]
    ps_full = full["particle_steps_per_s"] * full["wall_time_s"]
    ps_fill = fill["particle_steps_per_s"] * fill["wall_time_s"] - n  # less its one benchmark step
    steps = full["steps"] - (fill["steps"] - 1)
    # a binary that clocks its stages (lift_wall_time_s, final_settle_wall_time_s: from 2026-12-17) gives the
    # lift + settle wall time directly; an older one (a baseline) only by the subtraction, noisy under load
    staged = "lift_wall_time_s" in full and "final_settle_wall_time_s" in full
    wall = (full["lift_wall_time_s"] + full["final_settle_wall_time_s"] if staged
            else full["wall_time_s"] - fill["wall_time_s"])
    rec = {
        "code": label, "rep": rep, "particles": n, "dt_s": full["dt_s"],
        "lift_time_s": full["lift_time_s"], "final_settle_time_s": full["final_settle_time_s"],
        "final_settled": full.get("final_settled"),
        "lift_settle_steps": steps, "lift_settle_particle_steps": ps_full - ps_fill,
        "lift_settle_wall_s": wall, "lift_settle_wall_from": "stage clocks" if staged else "subtraction", "lift_settle_particle_steps_per_s": (ps_full - ps_fill) / wall,
        "lift_settle_cpu_s": tf["cpu_s"] - tb["cpu_s"],
        "lift_settle_particle_steps_per_cpu_s": (ps_full - ps_fill) / (tf["cpu_s"] - tb["cpu_s"]),
        "fill_wall_s": fill["wall_time_s"], "fill_particle_steps": ps_fill,
        "fill_simulated_s": fill["fill_time_s"] + fill["fill_settle_time_s"], "fill_steps": fill["steps"] - 1,
        "whole_wall_s": full["wall_time_s"], "whole_particle_steps_per_s": full["particle_steps_per_s"],
        "process_wall_s": tf.get("process_wall_s"), "cpu_s": tf.get("cpu_s"), "rss_mb": tf.get("rss_mb"),
        "fill_process_wall_s": tb.get("process_wall_s"),
        "angle_height_deg": full["angle_height_deg"], "heap_height_m": full["heap_height_m"],
        "heap_state": full.get("heap_state"), "particles_on_base": full["particles_on_base"],
        "particles_spilled": full["particles_spilled"], "particles_carried": full["particles_carried"],
        "loads": loads(sys.argv[8]),
    }
else:
    log = json.loads(subprocess.check_output([sys.executable, os.path.join(here, "lammps_log.py"), sys.argv[4]]))
    height = json.loads(subprocess.check_output([sys.executable, os.path.join(here, "heap_height.py"), sys.argv[5]]))
    t = gnu_time(sys.argv[6])
    runs = [r for r in log["runs"] if r["steps"] > 0 or r is log["runs"][0]]
    pre, lift, settle = runs[0], runs[1], runs[-1]
    if len(runs) != 3:
        raise SystemExit(f"{sys.argv[4]}: expected the presettle, lift and settle runs, found {len(runs)} runs with steps")
    ps = lift["particle_steps"] + settle["particle_steps"]
    wall = lift["loop_s"] + settle["loop_s"]
    cpu = (lift["loop_s"] * lift["cpu_fraction"] + settle["loop_s"] * settle["cpu_fraction"]
           if "cpu_fraction" in lift and "cpu_fraction" in settle else None)
    rec = {
        "code": label, "rep": rep, "particles": lift["atoms_start"],
        "presettle_steps": pre["steps"], "presettle_wall_s": pre["loop_s"],
        "lift_steps": lift["steps"], "settle_steps": settle["steps"],
        "lift_settle_steps": lift["steps"] + settle["steps"], "lift_settle_particle_steps": ps,
        "lift_settle_wall_s": wall, "lift_settle_wall_from": "Loop time", "lift_settle_particle_steps_per_s": ps / wall,
        "lift_settle_cpu_s": cpu, "lift_settle_particle_steps_per_cpu_s": ps / cpu if cpu else None,
        "lift_wall_s": lift["loop_s"], "settle_wall_s": settle["loop_s"],
        "particles_end": settle["atoms_end"], "carried": log["printed"].get("carried"),
        "process_wall_s": t.get("process_wall_s"), "cpu_s": t.get("cpu_s"), "rss_mb": t.get("rss_mb"),
        "angle_height_deg": height["angle_height_deg"], "heap_height_m": height["heap_height_m"],
        "loads": loads(sys.argv[7]),
    }
print(json.dumps(rec))
