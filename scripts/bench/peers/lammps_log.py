#!/usr/bin/env python3
"""Figures of a LAMMPS / LIGGGHTS log of scripts/bench/peers/*_protocol.in: per run ("Loop time of T on P procs
for N steps with M atoms") its wall time, steps, atoms at the start and end, and its particle-steps, the
thermo output's atom counts integrated over the run's steps (trapezoid between thermo lines, which come at
least every 1000 steps and at each run's first and last step; a run stopped by fix halt has no line at its
last step: its count there is the Loop line's); plus the 'name value' lines the deck prints.

usage: lammps_log.py LOG   -> JSON {"runs": [{"loop_s", "steps", "atoms_start", "atoms_end", "particle_steps",
                                               "cpu_fraction" (LAMMPS' "% CPU use" of the loop)}...],
                                     "printed": {name: value}}
"""
import json
import re
import sys

runs, printed, thermo, header = [], {}, [], None
loop = re.compile(r"^Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms")
for line in open(sys.argv[1]):
    s = line.split()
    m = loop.match(line)
    if m:
        steps, atoms_end = int(m.group(2)), int(m.group(3))
        pts = list(thermo)
        if pts and pts[-1][0] < pts[0][0] + steps:  # a run stopped by fix halt prints no line at its last step
            pts.append((pts[0][0] + steps, atoms_end))
        ps = sum((b[0] - a[0]) * 0.5 * (a[1] + b[1]) for a, b in zip(pts, pts[1:]))
        runs.append({"loop_s": float(m.group(1)), "steps": steps,
                     "atoms_start": pts[0][1] if pts else None, "atoms_end": atoms_end,
                     "particle_steps": ps})
        thermo, header = [], None
        continue
    c = re.match(r"^([0-9.]+)% CPU use", line)
    if c and runs:  # LAMMPS: the loop's CPU time / its wall time (LIGGGHTS 3.8 does not print it)
        runs[-1]["cpu_fraction"] = float(c.group(1)) / 100
        continue
    if s and s[0] == "Step" and "Atoms" in s:
        header = s
        continue
    if header and len(s) == len(header):
        try:
            thermo.append((int(s[0]), int(s[header.index("Atoms")])))
        except ValueError:
            header = None
        continue
    if len(s) == 2 and s[0] in ("lift_steps", "carried"):
        printed[s[0]] = float(s[1])
print(json.dumps({"runs": runs, "printed": printed}))
